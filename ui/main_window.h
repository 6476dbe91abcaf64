#pragma once

#include "code_export.h"
#include "evaluation.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QMainWindow>
#include <QMessageBox>

#include <array>
#include <functional>
#include <memory>
#include <vector>

class QAction;
class QCheckBox;
class QComboBox;
class QMenu;
class QSettings;
class QToolBar;

namespace armtune::ui {

class ArmPanel;
class DisturbanceEditor;
class RequirementsPanel;
class ExplorerPanel;
class Document;
class GainSchedulePanel;
class MinTimePanel;
class GainsPanel;
class LoopPanel;
class PaperPanel;
class ParameterPanel;
struct ImageSize;
class Pins;
class PinsPanel;
class PolePlot;
class Evaluator;
class ResponsePlots;
class RecoveryStore;
struct RecoveredDesign;
class RobustnessPanel;

/// The status bar's message: one line whatever its length, elided at the window's edge with
/// the whole of it as the tool tip, so that a long message never moves the layout (issue 19.24).
class StatusLine : public QLabel {
public:
    using QLabel::QLabel;
    void setMessage(const QString& text);
    QString message() const { return m_message; }
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void elide();
    QString m_message;
};

/// The design window. It assembles the panels, the menus, the document and the evaluator, and
/// wires them so that a design flows one way: control -> document -> evaluator -> panels. With a
/// QSettings it restores the layout, the last design and the recent files on start and saves them
/// on close (tests pass a temporary file; without settings nothing persists).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// The limit the window sets on Qt's pixmap cache (QPixmapCache; Qt's default is 10 MB).
    static constexpr int kPixmapCacheKilobytes = 1024;
    /// glibc's mmap threshold the window sets (mallopt M_MMAP_THRESHOLD).
    static constexpr int kMmapThresholdBytes = 64 * 1024;

    explicit MainWindow(QSettings* settings = nullptr, QWidget* parent = nullptr);
    /// Stops every worker (the tuner, the explorer, the robustness study) at once before the
    /// panels wait for theirs, so that closing takes the longest of their stops, not the sum.
    ~MainWindow() override;

    Evaluator* evaluator() const { return m_evaluator; }
    Document* document() const { return m_document; }
    ParameterPanel* parameters() const { return m_parameters; }
    ResponsePlots* plots() const { return m_plots; }
    GainsPanel* gains() const { return m_gains; }
    LoopPanel* loop() const { return m_loop; }
    PolePlot* poles() const { return m_poles; }
    ArmPanel* arm() const { return m_arm; }
    PaperPanel* paper() const { return m_paper; }
    DisturbanceEditor* disturbances() const { return m_disturbances; }
    RequirementsPanel* requirements() const { return m_requirements; }
    ExplorerPanel* explorer() const { return m_explorer; }
    GainSchedulePanel* schedule() const { return m_schedule; }
    MinTimePanel* minTime() const { return m_minTime; }
    RobustnessPanel* robustness() const { return m_robustness; }
    /// The pinned designs and their line under the plots.
    Pins* pins() const { return m_pins; }
    PinsPanel* pinsPanel() const { return m_pinsPanel; }
    QComboBox* plantChoice() const { return m_plantChoice; }
    /// The toolbar's show/hide box of a controller; those beyond the paper are in the toolbar
    /// only while their switch is on (isVisible() false otherwise).
    QCheckBox* controllerToggle(Controller c) const {
        return m_toggles[static_cast<std::size_t>(c)];
    }
    QString statusText() const;
    /// Help > About: the version, the paper's citation and the licence (rich text).
    QString aboutText() const;
    /// Help > Keyboard shortcuts: every action with a key, from the actions (rich text).
    QString shortcutsText() const;
    QStringList recentFiles() const { return m_recent; }

    /// Replaces the whole design as one undoable step (presets, examples).
    void setDesign(const DesignInput& input);
    /// Design > Pin the design: pins the design shown (its evaluation) and says so in the
    /// status line; with Pins::kMaxPins pinned, refuses, says why (in the error colour) and
    /// returns false. Not an undoable step: pins are not part of the design.
    bool pinDesign();
    /// Makes pin `index` the design being edited, as one undoable step ("Change to pin A");
    /// nothing (and no step) when it is the design already.
    void restorePin(int index);

    /// Crash recovery (RecoveryStore): from now on the unsaved changes are kept in `folder`
    /// (defaultRecoveryFolder() for the application) and a failed write is said in the status
    /// line. Off unless called, so that tests' windows leave nothing behind.
    void enableRecovery(const QString& folder);
    RecoveryStore* recovery() const { return m_recovery; }
    /// Offers the designs of windows that did not close normally (their processes are gone),
    /// newest first, until one is restored: restored, it is the design being edited, with its
    /// file name and its modified mark; discarded, its file is removed. Returns how many were
    /// restored (0 or 1).
    int offerRecovery();
    /// Test hook for offerRecovery()'s question: true restores.
    void setRecoveryQuestion(std::function<bool(const RecoveredDesign&)> ask) {
        m_askRecover = std::move(ask);
    }

    /// File operations; on failure the error is shown and false returned.
    bool openFile(const QString& path);
    bool saveFile();
    bool saveFileAs(const QString& path);
    /// Asks whether to save unsaved changes; false when the user cancels.
    bool maybeSave();
    /// File > Open Recent's entry: a file that is gone is said so and leaves the list, before
    /// any question about unsaved changes; otherwise as Open.
    bool openRecent(const QString& path);
    /// The folder the file dialogs start in: the last one a file was opened, saved or
    /// exported in.
    QString lastFolder() const { return m_lastFolder; }

    /// What a file dialog is asked: its caption, its filters (";;"-separated), whether it
    /// saves, and the folder it starts in (the last one used).
    struct FileRequest {
        QString caption;
        QString filter;
        bool save = false;
        QString folder;
    };
    /// A file dialog's answer: the name chosen (empty when cancelled) and the filter selected.
    struct FileChoice {
        QString path;
        QString filter;
    };

    /// Test hooks for the dialogs: the unsaved-changes question, file choice, error display.
    void setSaveQuestion(std::function<QMessageBox::StandardButton()> ask) {
        m_ask = std::move(ask);
    }
    void setFileChooser(std::function<FileChoice(const FileRequest&)> choose) {
        m_choose = std::move(choose);
    }
    /// A chooser that names a file only; the selected filter is then the first one.
    void setFileChooser(
        std::function<QString(const QString& caption, const QString& filter, bool save)> choose);
    void setErrorSink(std::function<void(const QString&)> show) { m_showError = std::move(show); }
    /// The picture-size question of the image exports: false when cancelled; else `size` as
    /// asked and `custom` true when it is not the default (see ImageSize).
    void setImageSizeQuestion(std::function<bool(ImageSize& size, bool& custom)> ask) {
        m_askSize = std::move(ask);
    }
    /// The controller-code export's question (askCodeExport): false when cancelled; else
    /// `choice` as asked (it starts as the last one).
    void setCodeExportQuestion(std::function<bool(CodeExportChoice& choice)> ask) {
        m_askCode = std::move(ask);
    }

protected:
    void closeEvent(QCloseEvent* event) override;
    /// Lets the window's shortcuts (undo, redo, save, export...) win over a spin box that has
    /// focus: its typed value is committed first, then the shortcut runs.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void setDefaultDialogs();
    void buildDocks();
    void buildToolBar();
    void buildFileMenu();
    void buildExportMenu(QMenu* menu);
    void buildEditMenu();
    void buildDesignMenu();
    void buildViewMenu();
    void buildHelpMenu();
    /// Puts every dock where the first start has it (buildDocks(), Help > Reset layout), for
    /// the window's width: the z-plane beside the arm when the right column has room for both,
    /// tabbed with it when not; then sizeDocks().
    void placeDocks();
    /// The docks' widths for the window's: the plots keep at least half of it down to 1280 px
    /// (issue 11.12), and the docks stop growing at 420 and 760 px, so that on a 4K screen the
    /// extra room goes to the plots.
    void sizeDocks();
    void resetLayout();
    void showInformation(const QString& title, const QString& text);
    void connectPanels();
    /// Pins -> the plots, the gain table, the Loop panel; the pins' line -> the document.
    void connectPins();
    void showEvaluation(std::shared_ptr<const Evaluation> evaluation);
    /// Gives the heap's free pages back to the system (glibc's malloc_trim), at most every
    /// kTrimIntervalMs.
    void returnFreedMemory();
    void updateTitle();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void restoreSession();
    /// Keeps the window on its screen's available area (issue 11.12, 11.13): the default size
    /// or a restored geometry that does not fit is shrunk (never below the layout's minimum)
    /// and moved onto the screen; one that fits is left alone.
    void fitToScreen();
    void saveSession();
    void exportWith(const QString& caption, const QString& filter,
                    const std::function<QString(const QString&)>& write);
    /// Asks for a file; a name without an extension gets the selected filter's (issue 19.18).
    /// Empty when cancelled.
    QString chooseFile(const QString& caption, const QString& filter, bool save);
    /// Remembers the folder of `path` for the next dialog.
    void useFolder(const QString& path);
    /// The status line: `text`, in the error colour when `error`.
    void showStatus(const QString& text, bool error = false);
    /// Restores the saved window geometry, unless it is absurd (issue 19.17).
    void restoreWindowGeometry(const QByteArray& saved);
    /// The plant choice and the curves' check boxes as the last session left them.
    void restoreViewChoices();
    /// The recent files from the settings, corrupt entries dropped; what went wrong, if anything.
    QString restoreRecent();
    Plant metricsPlant() const;
    /// Puts the toggles of the controllers beyond the paper in the toolbar while they are on.
    void showToggles(const Design& design);

    /// The version of the saved dock arrangement (QMainWindow::saveState); raised when the
    /// default layout changes, so that an older one is not restored over it.
    static const int kLayoutVersion;
    QSettings* m_settings;
    bool m_layoutRestored = false; ///< the docks as the last session left them
    Evaluator* m_evaluator = nullptr;
    /// The evaluation the panels show (the last one the evaluator published).
    std::shared_ptr<const Evaluation> m_shown;
    Document* m_document = nullptr;
    ParameterPanel* m_parameters = nullptr;
    ResponsePlots* m_plots = nullptr;
    GainsPanel* m_gains = nullptr;
    LoopPanel* m_loop = nullptr;
    PolePlot* m_poles = nullptr;
    ArmPanel* m_arm = nullptr;
    PaperPanel* m_paper = nullptr;
    DisturbanceEditor* m_disturbances = nullptr;
    RequirementsPanel* m_requirements = nullptr;
    ExplorerPanel* m_explorer = nullptr;
    GainSchedulePanel* m_schedule = nullptr;
    RobustnessPanel* m_robustness = nullptr;
    MinTimePanel* m_minTime = nullptr;
    Pins* m_pins = nullptr;
    PinsPanel* m_pinsPanel = nullptr;
    QComboBox* m_plantChoice = nullptr;
    QToolBar* m_toolBar = nullptr;
    std::vector<const QAction*> m_shortcutActions; ///< the actions with a key, for eventFilter()
    std::array<QCheckBox*, kControllers.size()> m_toggles{};
    std::array<QAction*, kControllers.size()> m_toggleActions{}; ///< their places in the toolbar
    StatusLine* m_status = nullptr;
    QMenu* m_recentMenu = nullptr;
    QStringList m_recent;
    std::function<QMessageBox::StandardButton()> m_ask;
    std::function<FileChoice(const FileRequest&)> m_choose;
    QString m_lastFolder;
    /// What the last session's settings lost, shown until the first edit.
    QString m_notice;
    std::function<void(const QString&)> m_showError;
    std::function<bool(ImageSize&, bool&)> m_askSize;
    std::function<bool(CodeExportChoice&)> m_askCode;
    std::function<bool(const RecoveredDesign&)> m_askRecover;
    RecoveryStore* m_recovery = nullptr;
    static constexpr qint64 kTrimIntervalMs = 1000;
    QElapsedTimer m_trimClock;
    CodeExportChoice m_codeChoice; ///< the last controller-code export's answer
};

} // namespace armtune::ui
