#include "app/gui/main_window.h"
#include "core/version.h"

#include <QApplication>
#include <QCloseEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPixmap>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("NorthSeek"));
    setObjectName(QStringLiteral("MainWindow"));

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    auto* title = new QLabel(tr("NorthSeek: gyrocompassing bench"), central);
    QFont f = title->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    title->setFont(f);
    layout->addWidget(title);
    layout->addWidget(new QLabel(tr("Simulated bench ready."), central));
    layout->addStretch(1);
    setCentralWidget(central);

    auto* fileMenu = menuBar()->addMenu(tr("&File"));
    fileMenu->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    auto* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(tr("&About NorthSeek"), this, [this] {
        QMessageBox::about(this, tr("About NorthSeek"),
                           tr("%1\nNorth finding with a MEMS gyroscope on a turntable.")
                               .arg(QString::fromStdString(northseek::versionLine("NorthSeek"))));
    });
    statusBar()->showMessage(tr("Idle"));
    resize(1280, 800);
    restoreLayout();
}

MainWindow::~MainWindow() = default;

bool MainWindow::saveScreenshot(const QString& file) { return grab().save(file, "PNG"); }

void MainWindow::closeEvent(QCloseEvent* event) {
    saveLayout();
    event->accept();
}

void MainWindow::restoreLayout() {
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveLayout() {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
}
