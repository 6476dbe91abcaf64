#pragma once

#include "colors.h"
#include "evaluation.h"

#include <QWidget>

#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace armtune::ui {

/// A drawing of the arm at one instant: pivot, rod at theta from the downward vertical, the
/// setpoint as a dashed ray.
class ArmDrawing : public QWidget {
    Q_OBJECT
public:
    explicit ArmDrawing(QWidget* parent = nullptr);
    void setState(double theta, double setpoint, const QColor& color);
    double theta() const { return m_theta; }
    QSize sizeHint() const override { return {220, 220}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double m_theta = 0.0;
    double m_setpoint = 0.0;
    QColor m_color = colors::reference();
};

/// Animates one selected response: play/pause and a time scrubber; the time is sent to the
/// plots as a cursor.
class ArmPanel : public QWidget {
    Q_OBJECT
public:
    explicit ArmPanel(QWidget* parent = nullptr);
    void setEvaluation(std::shared_ptr<const Evaluation> evaluation);
    /// Shows the selected response at time t (s), clamped to the run.
    void setTime(double t);
    double time() const { return m_time; }
    void setPlaying(bool playing);
    bool isPlaying() const;
    ArmDrawing* drawing() const { return m_drawing; }
    QComboBox* responseChoice() const { return m_choice; }
    QSlider* scrubber() const { return m_scrubber; }

signals:
    void timeChanged(double t);

protected:
    /// Pauses the animation when the panel is no longer seen (its dock closed, or another tab
    /// in front): nothing would be left to stop it with (issue 19.22).
    void hideEvent(QHideEvent* event) override;

private:
    void advance();
    void show();
    double duration() const;

    ArmDrawing* m_drawing = nullptr;
    QComboBox* m_choice = nullptr;
    QToolButton* m_play = nullptr;
    QSlider* m_scrubber = nullptr;
    QLabel* m_timeLabel = nullptr;
    QTimer* m_timer = nullptr;
    std::shared_ptr<const Evaluation> m_evaluation;
    double m_time = 0.0;
    qint64 m_lastTick = 0;
};

} // namespace armtune::ui
