// The pinned designs' columns of the gain table (ui/pins.h): a block of the current design's
// columns for each pin, after them, computed once from the pin's evaluation.

#include "gains_model.h"

#include "fields.h"

#include <QFont>

#include <algorithm>

namespace armtune::ui {

Controller GainsModel::controllerOf(int column) {
    const int base = std::max(column, 0) % kColumnCount;
    for (Controller c : kControllers) {
        if (GainsModel::column(c) == base) {
            return c;
        }
    }
    return Controller::None;
}

void GainsModel::setPins(const std::vector<Pin>& pins, Plant metricsPlant) {
    bool same = pins.size() == m_pinned.size();
    for (std::size_t i = 0; same && i < pins.size(); ++i) {
        same = pins[i].id == m_pinned[i].id;
    }
    if (same && metricsPlant == m_pinnedPlant) { // renamed, at most
        for (std::size_t i = 0; i < pins.size(); ++i) {
            if (m_pinned[i].name != pins[i].name) {
                m_pinned[i].name = pins[i].name;
                const int first = (1 + static_cast<int>(i)) * kColumnCount;
                emit headerDataChanged(Qt::Horizontal, first, first + kColumnCount - 1);
            }
        }
        return;
    }
    beginResetModel();
    std::vector<PinnedBlock> blocks;
    m_pinnedPlant = metricsPlant;
    for (const Pin& pin : pins) {
        PinnedBlock block;
        block.id = pin.id;
        block.name = pin.name;
        block.evaluation = pin.evaluation;
        computePinned(block);
        blocks.push_back(std::move(block));
    }
    m_pinned = std::move(blocks);
    endResetModel();
}

void GainsModel::setPinnedPlant(Plant plant) {
    if (plant == m_pinnedPlant) {
        return;
    }
    m_pinnedPlant = plant;
    for (PinnedBlock& block : m_pinned) {
        computePinned(block);
    }
    if (!m_pinned.empty()) {
        emit dataChanged(index(0, kColumnCount), index(kRowCount - 1, columnCount() - 1));
    }
}

void GainsModel::computePinned(PinnedBlock& block) const {
    block.cells = std::make_unique<Cells>();
    computeCells(*block.cells, *block.evaluation, m_pinnedPlant);
}

const GainsCell& GainsModel::pinnedCell(int row, int column) const {
    const PinnedBlock& block = m_pinned[static_cast<std::size_t>(pinOf(column))];
    return (*block.cells)[offset(row, column % kColumnCount)];
}

QString GainsModel::pinnedText(int pin, const QString& rowKey, Controller c) const {
    const int r = row(rowKey);
    if (r < 0 || pin < 0 || pin >= pinnedCount()) {
        return QString();
    }
    return cell(r, pinnedColumn(pin, c)).text;
}

QVariant GainsModel::pinnedHeader(int section, int role) const {
    const PinnedBlock& block = m_pinned[static_cast<std::size_t>(pinOf(section))];
    const int base = section % kColumnCount;
    switch (role) {
    case Qt::DisplayRole:
        return block.name + QStringLiteral(": ") + headerData(base, Qt::Horizontal).toString();
    case Qt::ForegroundRole:
        return headerData(base, Qt::Horizontal, role);
    case Qt::FontRole: {
        QFont italic;
        italic.setItalic(true);
        return italic;
    }
    case Qt::ToolTipRole:
        return tr("Pinned design %1: %2\n%3")
            .arg(block.name, headerData(base, Qt::Horizontal, role).toString(),
                 QString::fromStdString(
                     designCaption(block.evaluation->input, CaptionSymbols::Window)));
    default:
        return QVariant();
    }
}

} // namespace armtune::ui
