#include "document.h"

#include "design_file.h"
#include "fields.h"

#include <QFileInfo>
#include <QUndoCommand>
#include <QUndoStack>

#include <string>

namespace armtune::ui {

const FieldSpec* followerOf(const FieldSpec& field) {
    for (const FieldSpec& f : designFields()) {
        if (f.follows[0] != '\0' && std::string(f.switchKey) == field.key) {
            return &f;
        }
    }
    return nullptr;
}

/// One change of the design: the inputs before and after.
class DesignCommand : public QUndoCommand {
public:
    DesignCommand(Document* doc, DesignInput before, DesignInput after, const QString& what,
                  QString field, int generation, bool mergeable)
        : QUndoCommand(QObject::tr("Change %1").arg(what)), m_doc(doc), m_before(std::move(before)),
          m_after(std::move(after)), m_field(std::move(field)), m_generation(generation),
          m_mergeable(mergeable) {}

    void undo() override { m_doc->apply(m_before); }
    void redo() override { m_doc->apply(m_after); }
    int id() const override { return m_mergeable ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const DesignCommand*>(other);
        if (o->m_field != m_field || o->m_generation != m_generation) {
            return false;
        }
        m_after = o->m_after;
        setObsolete(m_after == m_before); // dragged back to where it started
        return true;
    }

private:
    Document* m_doc;
    DesignInput m_before, m_after;
    QString m_field;
    int m_generation;
    bool m_mergeable;
};

Document::Document(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
    m_undo->setUndoLimit(kUndoLimit);
    connect(m_undo, &QUndoStack::cleanChanged, this, &Document::titleChanged);
}

QString Document::displayName() const {
    if (!m_path.isEmpty()) {
        return QFileInfo(m_path).fileName();
    }
    return m_untitledName.isEmpty() ? tr("Untitled") : m_untitledName;
}

bool Document::isModified() const { return !m_undo->isClean(); }

void Document::apply(const DesignInput& input) {
    m_input = input;
    emit inputChanged(m_input);
}

void Document::setField(const QString& key, double value, bool dragging) {
    const FieldSpec* f = findField(key.toStdString());
    if (!f) {
        return;
    }
    DesignInput after = m_input;
    const FieldSpec* follower = followerOf(*f);
    if (follower && value == follower->switchOn) {
        follower->setSwitch(after, true); // from the model's value
    } else {
        f->set(after, value);
    }
    // Unchecking "Linearize at the setpoint" starts θ0 where the model was linearized, at θr,
    // not at a θ0 left from before (0 for a new design; issue 19.24).
    if (f->key == std::string("linearization") &&
        m_input.linearization == Linearization::AtSetpoint &&
        after.linearization == Linearization::AtTheta0) {
        after.theta0 = m_input.setpoint;
    }
    clampToLimits(after);
    push(after, QString::fromStdString(f->label()), dragging, key);
}

void Document::push(const DesignInput& after, const QString& what, bool dragging,
                    const QString& key) {
    if (after == m_input) {
        return; // nothing changed: no step
    }
    if (!dragging || !m_dragOpen || key != m_dragField) {
        ++m_dragGeneration;
    }
    m_dragOpen = dragging;
    m_dragField = key;
    m_undo->push(new DesignCommand(this, m_input, after, what, key, m_dragGeneration, dragging));
}

void Document::endDrag() {
    m_dragOpen = false;
    ++m_dragGeneration;
}

void Document::replace(const DesignInput& after, const QString& what) {
    endDrag();
    emit designReplaced();
    push(after, what, false, what);
}

void Document::load(const DesignInput& input, const QString& path) {
    m_undo->clear();
    m_path = path;
    emit designReplaced();
    apply(input);
    m_undo->setClean();
    emit titleChanged();
}

void Document::newDesign() {
    m_untitledName.clear();
    load(presetInput(Preset::Paper), QString());
}

QString Document::open(const QString& path) {
    try {
        const DesignInput in = readDesignFile(path.toStdString());
        m_untitledName.clear();
        load(in, path);
        return {};
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
}

QString Document::openText(const QByteArray& json, const QString& name) {
    try {
        const DesignInput in = designFromJson(json.toStdString());
        m_untitledName = name;
        load(in, QString());
        return {};
    } catch (const std::exception& e) {
        return name + QStringLiteral(": ") + QString::fromUtf8(e.what());
    }
}

void Document::restoreRecovered(const DesignInput& input, const QString& path,
                                const QString& name) {
    m_untitledName = path.isEmpty() ? name : QString();
    load(input, path);
    m_undo->resetClean(); // unsaved, and no undo reaches a saved state: there is none
}

QString Document::saveAs(const QString& path) {
    try {
        writeDesignFile(path.toStdString(), m_input);
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    m_path = path;
    m_untitledName.clear();
    m_undo->setClean();
    emit titleChanged();
    return {};
}

} // namespace armtune::ui
