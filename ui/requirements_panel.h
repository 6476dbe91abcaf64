#pragma once

#include "design_input.h"
#include "tuner.h"

#include "mailbox.h"

#include <QAbstractTableModel>
#include <QThreadPool>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace armtune::ui {

/// The design's requirements as an editable table (docs/method.md section 12): on (a check
/// box), the kind (a list, with the delay margin in seconds or in samples), the bound with its
/// unit, robust (a check box). An edit emits edited() with the whole new list; a bound out of
/// its range is refused (refused() names the range) and the last good list kept.
class RequirementsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { kOn, kKind, kBound, kRobust, kColumns };
    /// The kind column's choices: the kinds in order, then the delay margin in samples.
    static constexpr int kDelayInSamples = 10;

    explicit RequirementsModel(QObject* parent = nullptr);

    /// Shows `list` (without emitting edited()).
    void setRequirements(const std::vector<Requirement>& list);
    const std::vector<Requirement>& requirements() const { return m_list; }

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    /// kOn, kRobust: Qt::CheckStateRole; kKind: the kind's index (kDelayInSamples: the delay
    /// margin in samples); kBound: a number or its text in the C or the system locale.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

signals:
    void edited(const std::vector<armtune::Requirement>& list);
    void refused(const QString& message);

private:
    std::vector<Requirement> m_list;
};

/// A typical bound of `kind` (what a new requirement of that kind starts at).
Requirement typicalRequirement(RequirementKind kind);

/// The Requirements tab: the table with Add and Remove, and the tuner below it (the
/// controller, the fields to vary, the objective, Tune with a progress bar and Cancel). The
/// tuner runs on a worker thread; its result is offered to the window as one step
/// (applyRequested()), the varied fields set on the design as it is then.
class RequirementsPanel : public QWidget {
    Q_OBJECT
public:
    explicit RequirementsPanel(QWidget* parent = nullptr);
    ~RequirementsPanel() override;

    /// Shows the requirements of `in`; the tuner starts from it.
    void setInput(const DesignInput& in);

    QTableView* table() const { return m_table; }
    RequirementsModel* model() const { return m_model; }
    QPushButton* tuneButton() const { return m_tune; }
    QPushButton* cancelButton() const { return m_cancel; }
    QProgressBar* progress() const { return m_progress; }
    QComboBox* controllerChoice() const { return m_controller; }
    QComboBox* objectiveChoice() const { return m_objective; }
    /// The check box of a varied field: "q1", "q2", "r", "period".
    QCheckBox* varyBox(const QString& name) const;
    /// The last message (a refused bound, the tuner's outcome).
    QString message() const;
    /// The tuner's time budget (TuneSpec::maxSeconds; 300 s unless a test shortens it).
    void setTimeBudget(double seconds) { m_timeBudget = seconds; }
    bool isTuning() const { return m_running; }
    /// How many tunes started (a request made while one runs stops it and starts anew).
    int tuneRuns() const { return m_runs; }
    /// The last tuner result, when one ended.
    const std::optional<TuneResult>& lastResult() const { return m_result; }

public slots:
    void addRequirement();
    void removeSelected();
    /// Starts the tuner on the current design. While one runs, that one stops at its next
    /// evaluation and the tuner starts again on the design as it is then: the newest request
    /// wins, and only it is applied.
    void startTune();
    /// Stops the tune under way (at its next evaluation) and any request waiting behind it.
    void cancelTune();
    /// Applies the last result even though it misses a requirement (the closest).
    void applyClosest();

signals:
    void edited(const std::vector<armtune::Requirement>& list);
    /// `after` is the design with the tuner's fields; `what` names the step for undo.
    void applyRequested(const armtune::DesignInput& after, const QString& what);

private:
    void showMessage(const QString& text, bool error);
    void progressed(int done, int budget);
    void finished(std::shared_ptr<const TuneResult> result, QString error, TuneSpec spec);
    DesignInput withTunedFields(const TuneResult& result, const TuneSpec& spec) const;
    void updateButtons();

    DesignInput m_input;
    RequirementsModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    QComboBox* m_controller = nullptr;
    QComboBox* m_objective = nullptr;
    std::vector<QCheckBox*> m_vary;
    QPushButton* m_tune = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_applyClosest = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_message = nullptr;
    double m_timeBudget = TuneSpec{}.maxSeconds;
    Mailbox m_mailbox; // before the pool, which waits for the workers first
    QThreadPool m_pool;
    std::shared_ptr<std::atomic<bool>> m_stop;
    bool m_running = false;
    bool m_restart = false; ///< a newer request waits for the running tune to stop
    int m_runs = 0;
    std::optional<TuneResult> m_result;
    std::optional<TuneSpec> m_resultSpec;
};

} // namespace armtune::ui
