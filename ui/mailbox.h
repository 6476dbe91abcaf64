#pragma once

#include <QObject>

#include <deque>
#include <functional>
#include <mutex>

namespace armtune::ui {

/// How a worker thread hands its results to the window's thread. post() queues a call under a
/// std::mutex and asks, by name, for drain() on the thread the mailbox lives in, which runs
/// the calls in the order they were posted.
///
/// Qt's own queued calls (QMetaObject::invokeMethod with a lambda) synchronize through
/// QMutex, which is a futex on Linux and is invisible to ThreadSanitizer, because Debian's Qt
/// is not instrumented. The lambda's captures are written on the worker and read on the
/// window's thread. So whenever the window's thread was awake and took the event without
/// reading the dispatcher's eventfd (the only synchronization TSan sees), TSan reported a race
/// on the captures: a false report, and a CI pass that failed once in several runs. Here the
/// calls cross under a std::mutex, which TSan sees. The call Qt queues has no arguments and
/// runs only inside Qt.
///
/// A member of the object whose workers post to it, declared before their QThreadPool, so that
/// the pool waits for the workers before the mailbox goes. Calls still queued then are dropped
/// with it, as Qt drops the events of a deleted receiver.
class Mailbox : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// From any thread: run `call` on the mailbox's thread, after the calls posted before it.
    void post(std::function<void()> call);

    /// How many calls have been posted and not run yet (tests).
    std::size_t pending() const;

private:
    Q_INVOKABLE void drain();

    mutable std::mutex m_mutex;
    std::deque<std::function<void()>> m_calls;
};

} // namespace armtune::ui
