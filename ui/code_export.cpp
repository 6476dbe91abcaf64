#include "code_export.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardItemModel>

#include <algorithm>
#include <stdexcept>

namespace armtune::ui {

namespace {

/// The controllers with a C form, in the order of the menu.
constexpr Controller kCodeControllers[] = {Controller::Deadbeat,      Controller::Lqr,
                                           Controller::LqrFinite,     Controller::Lqi,
                                           Controller::DeadbeatDelay, Controller::LqrDelay};

} // namespace

QString codeUnavailable(const Evaluation& e, Controller c) {
    if (!hasControllerCode(c)) {
        return QObject::tr("%1 has no C form").arg(QString::fromUtf8(controllerWords(c)));
    }
    if (controllerOff(e.design, c)) {
        return QObject::tr("turn it on in the Controllers section first");
    }
    const std::string why = controllerUnavailable(e.design, c);
    return QString::fromStdString(why);
}

bool askCodeExport(QWidget* parent, const Evaluation& e, CodeExportChoice& choice) {
    QDialog dialog(parent);
    dialog.setWindowTitle(QObject::tr("Export the controller code"));
    auto* note = new QLabel(QObject::tr(
        "Portable C99 for the controller board: armtune_controller.h and .c (no allocation, "
        "nothing beyond the C library) and test_vectors.csv, the closed loop on the real arm "
        "that the code reproduces."));
    note->setWordWrap(true);
    auto* controller = new QComboBox;
    controller->setObjectName("codeController");
    auto* items = new QStandardItemModel(controller);
    int chosen = -1;
    for (Controller c : kCodeControllers) {
        auto* item = new QStandardItem(QString::fromUtf8(controllerWords(c)));
        item->setData(static_cast<int>(c), Qt::UserRole);
        const QString why = codeUnavailable(e, c);
        if (!why.isEmpty()) {
            item->setEnabled(false);
            item->setToolTip(why);
        } else if (chosen < 0 || c == choice.controller) {
            chosen = items->rowCount();
        }
        items->appendRow(item);
    }
    controller->setModel(items);
    controller->setCurrentIndex(std::max(chosen, 0));
    auto* precision = new QComboBox;
    precision->setObjectName("codePrecision");
    precision->addItem(QObject::tr("double"), static_cast<int>(CodePrecision::Double));
    precision->addItem(QObject::tr("float (single precision FPU)"),
                       static_cast<int>(CodePrecision::Float));
    precision->setCurrentIndex(choice.precision == CodePrecision::Float ? 1 : 0);
    auto* folder = new QLineEdit(QDir::toNativeSeparators(choice.folder));
    folder->setObjectName("codeFolder");
    folder->setMinimumWidth(320);
    auto* browse = new QPushButton(QObject::tr("Browse…"));
    QObject::connect(browse, &QPushButton::clicked, &dialog, [&dialog, folder] {
        const QString dir = QFileDialog::getExistingDirectory(
            &dialog, QObject::tr("The folder for the controller code"), folder->text());
        if (!dir.isEmpty()) {
            folder->setText(QDir::toNativeSeparators(dir));
        }
    });
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(folder, 1);
    folderRow->addWidget(browse);
    auto* form = new QFormLayout(&dialog);
    form->addRow(note);
    form->addRow(QObject::tr("Controller"), controller);
    form->addRow(QObject::tr("Precision"), precision);
    form->addRow(QObject::tr("Folder"), folderRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QPushButton* ok = buttons->button(QDialogButtonBox::Ok);
    ok->setText(QObject::tr("Export"));
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (chosen < 0) {
        ok->setEnabled(false);
        ok->setToolTip(QObject::tr("No controller of this design can be written as C"));
    }
    QObject::connect(folder, &QLineEdit::textChanged, ok, [ok, folder, chosen] {
        ok->setEnabled(chosen >= 0 && !folder->text().trimmed().isEmpty());
    });
    ok->setEnabled(chosen >= 0 && !folder->text().trimmed().isEmpty());
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    choice.controller = static_cast<Controller>(controller->currentData().toInt());
    choice.precision = static_cast<CodePrecision>(precision->currentData().toInt());
    choice.folder = QDir::fromNativeSeparators(folder->text().trimmed());
    return true;
}

QString exportControllerCode(const Evaluation& e, const CodeExportChoice& choice) {
    if (const QString why = codeUnavailable(e, choice.controller); !why.isEmpty()) {
        return QObject::tr("cannot export %1: %2")
            .arg(QString::fromUtf8(controllerWords(choice.controller)), why);
    }
    if (choice.folder.trimmed().isEmpty()) {
        return QObject::tr("cannot export the controller code: no folder was given");
    }
    try {
        const ControllerCode code =
            generateControllerCode(e.input, e.design, choice.controller, choice.precision);
        writeControllerCode(code, choice.folder.toStdString());
        return {};
    } catch (const std::exception& ex) {
        return QString::fromUtf8(ex.what());
    }
}

} // namespace armtune::ui
