#pragma once

#include "design_input.h"

#include <QObject>
#include <QString>
#include <QStringList>

class QUndoStack;

namespace armtune::ui {

class Presenter;

/// The design being edited: its file, its undo history and its modified state. Every change
/// goes through here as one QUndoCommand holding the inputs before and after; a whole slider
/// drag is one step, and an edit that changes nothing is not pushed.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(Presenter* presenter, QObject* parent = nullptr);

    QUndoStack* undoStack() const { return m_undo; }
    const QString& filePath() const { return m_path; }
    /// The file name, or "Untitled".
    QString displayName() const;
    bool isModified() const;

    /// An edit of one field; `dragging` merges it with the previous edit of the same field
    /// while the slider is held.
    void edit(const DesignInput& after, const QString& field, bool dragging);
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
    /// Saves to `path` atomically. Returns the error message, or an empty string; a failed
    /// save keeps the old file and the modified state.
    QString saveAs(const QString& path);

signals:
    /// The input changed through the document (undo, redo, open, presets): panels show it.
    void inputReplaced(const armtune::DesignInput& input);
    /// The file name or the modified state changed.
    void titleChanged();

private:
    friend class DesignCommand;
    void apply(const DesignInput& input);
    void load(const DesignInput& input, const QString& path);

    Presenter* m_presenter;
    QUndoStack* m_undo;
    QString m_path;
    QString m_untitledName;
    bool m_dragOpen = false;
    QString m_dragField;
    int m_dragGeneration = 0;
};

} // namespace armtune::ui
