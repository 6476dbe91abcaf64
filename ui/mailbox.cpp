#include "mailbox.h"

#include <QPointer>

#include <utility>

namespace armtune::ui {

void Mailbox::post(std::function<void()> call) {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_calls.push_back(std::move(call));
    }
    QMetaObject::invokeMethod(this, "drain", Qt::QueuedConnection);
}

std::size_t Mailbox::pending() const {
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_calls.size();
}

void Mailbox::drain() {
    // One call at a time: a call that deletes the mailbox's owner (and so the mailbox) ends
    // the loop, as Qt drops the events of a deleted receiver.
    const QPointer<Mailbox> alive(this);
    while (alive) {
        std::function<void()> call;
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            if (m_calls.empty()) {
                return;
            }
            call = std::move(m_calls.front());
            m_calls.pop_front();
        }
        call();
    }
}

} // namespace armtune::ui
