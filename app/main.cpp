// The ArmTune design window.

#include "format.h"
#include "main_window.h"
#include "recovery.h"
#include "version.h"

#include "resident_memory.h"
#include <QApplication>
#include <QElapsedTimer>

#include <QFile>
#include <QIcon>
#include <QSettings>
#include <QTimer>
#include <QWindow>

#include <functional>

#include <cstdio>
#include <cstring>

namespace {
/// Calls `done` once, on the event loop turn after the window's first Expose event.
class FirstFrameFilter : public QObject {
public:
    explicit FirstFrameFilter(std::function<void()> done) : m_done(std::move(done)) {}
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Expose && !m_fired) {
            auto* window = static_cast<QWindow*>(watched);
            if (window->isExposed()) {
                m_fired = true;
                QTimer::singleShot(0, this, [this] { m_done(); });
            }
        }
        return false;
    }

private:
    std::function<void()> m_done;
    bool m_fired = false;
};

constexpr const char* kHelp = R"(Usage: armtune [FILE] [--first-frame] [--quit-after-first-frame]
       armtune --help | --version

The ArmTune design window: optimal position control of a one-link robot arm (the deadbeat
law and the LQR on the linearized, sampled arm, tried on the nonlinear one).

  FILE                       a design file (JSON) to open; by default the last design
  --first-frame              print the time from start to the first painted frame and the
                             resident memory then
  --quit-after-first-frame   the same, then exit (the smoke test and the start-up benchmark)
  --help                     print this help and exit
  --version                  print the version and exit
Qt's own options (-platform, -style, ...) are accepted too. The command line is armtune-cli.
)";

/// --help or --version anywhere: what to print, before any window or display is needed.
const char* informational(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            return kHelp;
        }
        if (std::strcmp(argv[i], "--version") == 0) {
            return "armtune " ARMTUNE_VERSION "\n";
        }
    }
    return nullptr;
}
} // namespace

int main(int argc, char** argv) {
    if (const char* text = informational(argc, argv)) {
        std::fputs(text, stdout);
        return 0;
    }
    QElapsedTimer clock;
    clock.start();
    QApplication app(argc, argv);
    armtune::ui::useDecimalPoint(); // '.' in every number, whatever the locale (README)
    QApplication::setApplicationName(QStringLiteral("ArmTune"));
    QApplication::setOrganizationName(QStringLiteral("ArmTune"));
    QApplication::setApplicationVersion(QStringLiteral(ARMTUNE_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/armtune.svg")));
    QGuiApplication::setDesktopFileName(QStringLiteral(ARMTUNE_APP_ID));

    // armtune [FILE] [--first-frame] [--quit-after-first-frame] (kHelp)
    bool reportFirstFrame = false, quitAfter = false;
    QString file;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--first-frame") == 0) {
            reportFirstFrame = true;
        } else if (std::strcmp(argv[i], "--quit-after-first-frame") == 0) {
            quitAfter = true;
        } else if (argv[i][0] != '-') {
            file = QString::fromLocal8Bit(argv[i]);
        } else {
            std::fprintf(stderr,
                         "armtune: unknown option '%s' (armtune [FILE] [--first-frame] "
                         "[--quit-after-first-frame]; armtune --help)\n",
                         argv[i]);
            return 2;
        }
    }
    QSettings settings; // the layout, the last design and the recent files
    armtune::ui::MainWindow window(&settings);
    if (!file.isEmpty()) {
        window.openFile(file);
    }
    // Crash recovery (README): the unsaved changes are kept in the data location, and those of
    // a window that did not close normally are offered once this one is up. Not for the
    // start-up measurement, which must not stop at a question.
    if (!reportFirstFrame && !quitAfter) {
        window.enableRecovery(armtune::ui::defaultRecoveryFolder());
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    }
    window.show();
    if (reportFirstFrame || quitAfter) {
        // The first frame is on screen once the window is exposed and painted, and the window
        // system has processed the drawing (sync).
        auto* filter = new FirstFrameFilter([&] {
            window.repaint();
            QApplication::sync();
            std::printf("first frame after %.1f ms, resident %.1f MB\n", clock.nsecsElapsed() / 1e6,
                        armtune::ui::residentMegabytes());
            std::fflush(stdout);
            if (quitAfter) {
                window.close();
                QApplication::quit();
            }
        });
        window.windowHandle()->installEventFilter(filter);
    }
    return QApplication::exec();
}
