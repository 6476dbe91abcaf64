#pragma once

#include "evaluation.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace armtune::ui {

/// The paper's printed values beside the computed ones, with the errata of docs/method.md
/// explained in one line each. For designs other than the paper's example it says so.
class PaperPanel : public QWidget {
    Q_OBJECT
public:
    explicit PaperPanel(QWidget* parent = nullptr);
    void setEvaluation(const Evaluation& evaluation);
    QTableWidget* table() const { return m_table; }

signals:
    void loadPaperExample();

private:
    QLabel* m_intro = nullptr;
    QTableWidget* m_table = nullptr;
};

} // namespace armtune::ui
