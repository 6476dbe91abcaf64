#pragma once

#include "design_input.h"
#include "fields.h"

#include <QObject>
#include <QString>
#include <QStringList>

class QUndoStack;

namespace armtune::ui {

/// The field whose switch is `field` and that `follows` a model field when it turns on (the
/// real arm's mass for "same as the model"), or nullptr.
const FieldSpec* followerOf(const FieldSpec& field);

/// The one owner of the design being edited: its input, its file, its undo history and its
/// modified state. Every change goes through here as one QUndoCommand holding the inputs
/// before and after; a whole slider drag is one step, and an edit that changes nothing is not
/// pushed. Whoever shows the design (the panels, the evaluator) listens to inputChanged().
class Document : public QObject {
    Q_OBJECT
public:
    /// The steps the history keeps (a whole drag is one): the oldest go beyond it, so that a
    /// long session's memory stays bounded (a step holds two designs, about 3.5 kB; test_soak).
    static constexpr int kUndoLimit = 1000;

    explicit Document(QObject* parent = nullptr);

    const DesignInput& input() const { return m_input; }
    QUndoStack* undoStack() const { return m_undo; }
    const QString& filePath() const { return m_path; }
    /// The file name, or "Untitled".
    QString displayName() const;
    bool isModified() const;

    /// Sets one field of core's table (its key, its value in the table's double form); the
    /// fields with cross limits follow (clampToLimits). A switch turned to the value that puts
    /// a following field in use starts that field at the model's value, in the same step
    /// (FieldSpec::setSwitch). `dragging` merges the step with the previous edit of the same
    /// field while the slider is held.
    void setField(const QString& key, double value, bool dragging);
    /// Ends a drag: the next edit is a new step.
    void endDrag();
    /// Replaces the design as one undoable step named `what` (a preset, the disturbances).
    void replace(const DesignInput& after, const QString& what);

    /// A new design (the paper's example), untitled, with an empty history.
    void newDesign();
    /// Opens a design file. On failure returns the message (with the field, and the line where
    /// known) and changes nothing; on success returns an empty string.
    QString open(const QString& path);
    /// Loads a design from JSON text as an untitled, unmodified document (the examples).
    QString openText(const QByteArray& json, const QString& name);
    /// Takes a design kept by crash recovery back: its input, its file (empty when it was
    /// untitled, then `name` is shown) and its modified mark, with an empty history.
    void restoreRecovered(const DesignInput& input, const QString& path, const QString& name);
    /// Saves to `path` atomically. Returns the error message, or an empty string; a failed
    /// save keeps the old file and the modified state.
    QString saveAs(const QString& path);

signals:
    /// The input changed (an edit, undo, redo, open, a preset).
    void inputChanged(const armtune::DesignInput& input);
    /// The file name or the modified state changed.
    void titleChanged();
    /// A whole design replaces the one shown (a preset, a file, an example, New), just
    /// before its inputChanged(); not sent for an edit of a field, undo or redo.
    void designReplaced();

private:
    friend class DesignCommand;
    void push(const DesignInput& after, const QString& what, bool dragging, const QString& key);
    void apply(const DesignInput& input);
    void load(const DesignInput& input, const QString& path);

    DesignInput m_input;
    QUndoStack* m_undo;
    QString m_path;
    QString m_untitledName;
    bool m_dragOpen = false;
    QString m_dragField;
    int m_dragGeneration = 0;
};

} // namespace armtune::ui
