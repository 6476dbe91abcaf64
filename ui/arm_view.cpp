#include "arm_view.h"

#include "colors.h"
#include "format.h"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QListView>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {
constexpr int kScrubSteps = 1000;
}

ArmDrawing::ArmDrawing(QWidget* parent) : QWidget(parent) {
    setObjectName("armDrawing");
    setMinimumSize(120, 120); // under the gains at 1280 x 720
    setToolTip(tr("The arm at the scrubber's time; θ is measured from the downward vertical"));
}

void ArmDrawing::setState(double theta, double setpoint, const QColor& color) {
    m_theta = theta;
    m_setpoint = setpoint;
    m_color = color;
    update();
}

void ArmDrawing::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QPointF pivot(width() / 2.0, height() / 2.0);
    const double len = 0.42 * std::min(width(), height());
    auto tip = [&](double angle) {
        // theta = 0 hangs straight down; positive angles swing counter-clockwise.
        return pivot + QPointF(len * std::sin(angle), len * std::cos(angle));
    };
    p.setPen(QPen(palette().mid().color(), 1.0, Qt::DotLine));
    p.drawEllipse(pivot, len, len);
    p.setPen(QPen(colors::disturbance(), 1.5, Qt::DashLine));
    p.drawLine(pivot, tip(m_setpoint));
    if (std::isfinite(m_theta)) {
        p.setPen(QPen(m_color, 7.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(pivot, tip(m_theta));
    }
    p.setPen(Qt::NoPen);
    p.setBrush(palette().text());
    p.drawEllipse(pivot, 5.0, 5.0);
}

ArmPanel::ArmPanel(QWidget* parent) : QWidget(parent) {
    m_drawing = new ArmDrawing(this);
    m_choice = new QComboBox(this);
    m_choice->setObjectName("animatedResponse");
    m_choice->setToolTip(tr("The response the arm drawing animates"));
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            m_choice->addItem(controllerName(c) + ", " + plantName(p),
                              static_cast<int>(Evaluation::index(c, p)));
        }
    }
    m_choice->setCurrentIndex(
        static_cast<int>(Evaluation::index(Controller::Lqr, Plant::Nonlinear)));
    m_play = new QToolButton(this);
    m_play->setObjectName("playPause");
    m_play->setCheckable(true);
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play or pause the animation (real time)"));
    m_scrubber = new QSlider(Qt::Horizontal, this);
    m_scrubber->setObjectName("timeScrubber");
    m_scrubber->setRange(0, kScrubSteps);
    m_scrubber->setToolTip(tr("Time of the drawing; moves the cursor on the plots"));
    m_timeLabel = new QLabel(this);
    m_timeLabel->setMinimumWidth(70);
    m_timer = new QTimer(this);
    m_timer->setInterval(33);

    auto* controls = new QHBoxLayout;
    controls->addWidget(m_play);
    controls->addWidget(m_scrubber, 1);
    controls->addWidget(m_timeLabel);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_choice);
    layout->addWidget(m_drawing, 1);
    layout->addLayout(controls);

    connect(m_choice, &QComboBox::currentIndexChanged, this, [this] { show(); });
    connect(m_play, &QToolButton::toggled, this, [this](bool on) { setPlaying(on); });
    connect(m_scrubber, &QSlider::valueChanged, this,
            [this](int v) { setTime(duration() * v / kScrubSteps); });
    connect(m_timer, &QTimer::timeout, this, &ArmPanel::advance);
}

double ArmPanel::duration() const {
    if (!m_evaluation) {
        return 0.0;
    }
    const auto& r = m_evaluation->response(Controller::None, Plant::Linear).result;
    return r.ok() && !r.value->time.empty() ? r.value->time.back() : 0.0;
}

void ArmPanel::setEvaluation(std::shared_ptr<const Evaluation> e) {
    m_evaluation = std::move(e);
    // The responses of a controller beyond the paper are listed while it is on.
    if (auto* list = qobject_cast<QListView*>(m_choice->view())) {
        for (int i = 0; i < m_choice->count(); ++i) {
            const Controller c =
                m_evaluation->responses[static_cast<std::size_t>(m_choice->itemData(i).toInt())]
                    .controller;
            list->setRowHidden(i, controllerOff(m_evaluation->design, c));
        }
    }
    m_time = std::min(m_time, duration());
    show();
}

void ArmPanel::setTime(double t) {
    m_time = std::clamp(t, 0.0, duration());
    show();
    emit timeChanged(m_time);
}

bool ArmPanel::isPlaying() const { return m_timer->isActive(); }

void ArmPanel::setPlaying(bool playing) {
    {
        const QSignalBlocker b(m_play);
        m_play->setChecked(playing);
    }
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    if (playing) {
        if (m_time >= duration()) {
            m_time = 0.0;
        }
        m_lastTick = QDateTime::currentMSecsSinceEpoch();
        m_timer->start();
    } else {
        m_timer->stop();
    }
}

void ArmPanel::hideEvent(QHideEvent* event) {
    QWidget::hideEvent(event);
    setPlaying(false);
}

void ArmPanel::advance() {
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double dt = (now - m_lastTick) / 1000.0;
    m_lastTick = now;
    setTime(m_time + dt);
    if (m_time >= duration()) {
        setPlaying(false);
    }
}

void ArmPanel::show() {
    {
        const QSignalBlocker b(m_scrubber);
        const double d = duration();
        m_scrubber->setValue(d > 0 ? static_cast<int>(std::lround(m_time / d * kScrubSteps)) : 0);
    }
    m_timeLabel->setText(QStringLiteral("t = %1 s").arg(formatValue(m_time, 4)));
    if (!m_evaluation) {
        return;
    }
    const auto index = static_cast<std::size_t>(m_choice->currentData().toInt());
    const Response& r = m_evaluation->responses[index];
    if (!r.result.ok()) {
        m_drawing->setState(NAN, m_evaluation->input.setpoint, colors::guide());
        m_drawing->setToolTip(QString::fromStdString(r.result.error));
        return;
    }
    const SimulationResult& s = *r.result.value;
    const std::vector<double>& t = s.fineTime;
    const std::vector<double>& a = s.fineAngle;
    // The last point at or before m_time (the fine trace repeats the time of a jump: take the
    // post-jump value).
    const auto it = std::upper_bound(t.begin(), t.end(), m_time + 1e-12);
    const std::size_t k = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
    m_drawing->setState(a[k], m_evaluation->input.setpoint, controllerColor(r.controller));
}

} // namespace armtune::ui
