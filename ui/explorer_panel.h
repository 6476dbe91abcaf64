#pragma once

#include "design_input.h"
#include "explorer.h"

#include "mailbox.h"

#include <QThreadPool>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QCPColorScale;
class QCPGraph;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QPushButton;

namespace armtune::ui {

/// The trade-off explorer (docs/method.md section 12.4): the LQR (or the LQI) designed over a
/// grid of R and q1 (and T), each design a dot at its settling time against its peak torque,
/// coloured by its delay margin; the Pareto front drawn through the designs no other beats in
/// both, the designs that meet the requirements ringed, the current design a star. Hovering
/// over a dot shows its values; a click adopts its R, q1 and T (one undo step, through
/// adoptRequested()). Computed on a worker thread whenever the design or the grid changes
/// while the panel is shown.
class ExplorerPanel : public QWidget {
    Q_OBJECT
public:
    /// The colour classes of the delay margin (the dots' graphs, lowest first).
    static constexpr int kClasses = 6;

    explicit ExplorerPanel(QWidget* parent = nullptr);
    ~ExplorerPanel() override;

    /// The design to explore around (its requirements, its period when the grid has none).
    void setInput(const DesignInput& in);
    /// Whether the panel is on screen: hidden, it computes nothing (a change waits).
    void setShown(bool shown);

    QCustomPlot* plot() const { return m_plot; }
    QLineEdit* rGrid() const { return m_r; }
    QLineEdit* q1Grid() const { return m_q1; }
    QLineEdit* periodGrid() const { return m_period; }
    QComboBox* controllerChoice() const { return m_controller; }
    QCPGraph* classGraph(int i) const { return m_classes[static_cast<std::size_t>(i)]; }
    QCPGraph* unstableGraph() const { return m_unstable; }
    QCPGraph* frontGraph() const { return m_front; }
    QCPGraph* meetsGraph() const { return m_meets; }
    QCPGraph* currentGraph() const { return m_current; }
    /// The last result (empty before the first): the grid's points, then the current design's
    /// own; and whether one is being computed.
    const std::vector<ExplorePoint>& points() const { return m_points; }
    bool isBusy() const { return m_running; }
    /// How many explorations started (a change while one runs stops it; only the newest
    /// change starts next).
    int computations() const { return m_computations; }
    /// Stops the exploration under way for good (the window is closing): nothing starts or
    /// is drawn after.
    void stopWork();
    QString message() const;
    /// The text hovering over point i shows.
    QString pointText(std::size_t i) const;
    /// The point drawn nearest pixel `pos` within 10 px, if any.
    std::optional<std::size_t> pointAt(const QPointF& pos) const;

signals:
    /// A click on a design: its R, q1 and period, for the window to set as one step.
    void adoptRequested(double r, double q1, double period);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void request();
    void start();
    void finished(std::shared_ptr<const std::vector<ExplorePoint>> points, QString error,
                  std::uint64_t generation);
    void draw();
    void showMessage(const QString& text, bool error);
    std::optional<ExploreSpec> spec(QString& error) const;

    DesignInput m_input;
    QLineEdit* m_r = nullptr;
    QLineEdit* m_q1 = nullptr;
    QLineEdit* m_period = nullptr;
    QComboBox* m_controller = nullptr;
    QLabel* m_message = nullptr;
    QCustomPlot* m_plot = nullptr;
    QCPColorScale* m_scale = nullptr;
    std::array<QCPGraph*, kClasses> m_classes{};
    QCPGraph* m_unstable = nullptr;
    QCPGraph* m_front = nullptr;
    QCPGraph* m_meets = nullptr;
    QCPGraph* m_current = nullptr;
    std::vector<ExplorePoint> m_points;
    std::vector<std::size_t> m_drawn; ///< the points with a dot (they settle)
    Mailbox m_mailbox;                // before the pool, which waits for the workers first
    QThreadPool m_pool;
    std::shared_ptr<std::atomic<bool>> m_stop;
    std::uint64_t m_generation = 0;
    bool m_running = false;
    bool m_pending = false;
    bool m_shown = false;
    bool m_closing = false;
    int m_computations = 0;
    double m_seconds = 0.0;
};

} // namespace armtune::ui
