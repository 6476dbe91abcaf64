// The ArmTune design window.

#include "main_window.h"

#include <QApplication>
#include <QElapsedTimer>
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
} // namespace

int main(int argc, char** argv) {
    QElapsedTimer clock;
    clock.start();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("ArmTune"));
    QApplication::setOrganizationName(QStringLiteral("ArmTune"));
    QApplication::setApplicationVersion(QStringLiteral(ARMTUNE_VERSION));

    // --first-frame: print the time from start to the first painted frame (for the smoke test
    // and the start-up benchmark); --quit-after-first-frame also exits then.
    bool reportFirstFrame = false, quitAfter = false;
    for (int i = 1; i < argc; ++i) {
        reportFirstFrame |= std::strcmp(argv[i], "--first-frame") == 0;
        quitAfter |= std::strcmp(argv[i], "--quit-after-first-frame") == 0;
    }
    armtune::ui::MainWindow window;
    window.show();
    if (reportFirstFrame || quitAfter) {
        // The first frame is on screen once the window is exposed and painted, and the window
        // system has processed the drawing (sync).
        auto* filter = new FirstFrameFilter([&] {
            window.repaint();
            QApplication::sync();
            std::printf("first frame after %.1f ms\n", clock.nsecsElapsed() / 1e6);
            std::fflush(stdout);
            if (quitAfter) {
                QApplication::quit();
            }
        });
        window.windowHandle()->installEventFilter(filter);
    }
    return QApplication::exec();
}
