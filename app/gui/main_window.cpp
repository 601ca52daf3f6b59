// The window's construction: the centre plot with its trace switches, the docks and their default layout,
// the status bar, and what is remembered between sessions (settings, geometry, dock state).
#include "app/gui/main_window.h"

#include "core/live/live_view.h"
#include "widgets/compass/bubble_level.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/panels/table_angle_readout.h"
#include "widgets/plots/allan_plot.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

using namespace northseek;

namespace {
QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* content) {
    auto* d = new QDockWidget(title, w);
    d->setObjectName(name); // saveState() needs names
    d->setWidget(content);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    return d;
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), live_(new live::LiveView(this)) {
    setObjectName(QStringLiteral("MainWindow"));
    setWindowTitle(tr("NorthSeek"));
    buildUi();
    buildMenus();
    bindLiveView();
    defaultState_ = saveState();
    fitToScreen();
    applyDefaultDockSizes();
    loadSettings();
    restoreLayout();
    updatePrediction();
    updateActions();
    showState(live_->stateName());
}

MainWindow::~MainWindow() {
    // Stop the run before the views it feeds are gone.
    live_->attach(nullptr);
    if (experiment_)
        experiment_->disconnect(this);
    experiment_.reset();
    replay_.reset();
}

void MainWindow::buildUi() {
    using namespace northseek::widgets;
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);

    // Centre: rate against time, with its trace switches.
    auto* centre = new QWidget(this);
    auto* cl = new QVBoxLayout(centre);
    cl->setContentsMargins(4, 2, 4, 2);
    auto* toggles = new QHBoxLayout;
    rateTime_ = new RateTimePlot(centre);
    auto toggle = [&](const QString& text, bool on, auto setter) {
        auto* c = new QCheckBox(text, centre);
        c->setChecked(on);
        connect(c, &QCheckBox::toggled, rateTime_, setter);
        toggles->addWidget(c);
        return c;
    };
    toggle(tr("Raw rate"), true, &RateTimePlot::setRawVisible);
    toggle(tr("Filtered rate"), true, &RateTimePlot::setFilteredVisible);
    toggle(tr("Table angle"), true, &RateTimePlot::setTableAngleVisible);
    toggle(tr("Phases"), true, &RateTimePlot::setPhasesVisible);
    auto* showAll = new QCheckBox(tr("Follow"), centre);
    showAll->setChecked(true);
    showAll->setToolTip(tr("Show the whole run as it grows (wheel zoom or drag stops following)"));
    connect(showAll, &QCheckBox::toggled, this, [this](bool on) {
        if (on)
            rateTime_->showAll();
    });
    toggles->addWidget(showAll);
    toggles->addStretch(1);
    // The mouse hint is the plot's tooltip: as a label it made the window too wide for a small screen.
    rateTime_->setToolTip(tr("Wheel: zoom time · drag: pan · double-click: all"));
    banner_ = new QLabel(centre);
    banner_->setWordWrap(true);
    banner_->setTextFormat(Qt::PlainText);
    banner_->setStyleSheet(QStringLiteral("QLabel { background: #fff3cd; color: #5c4400; border: 1px solid "
                                          "#e0b000; padding: 3px 6px; }"));
    banner_->hide();
    cl->addWidget(banner_);
    cl->addLayout(toggles);
    cl->addWidget(rateTime_, 1);
    setCentralWidget(centre);

    devices_ = new DevicePanel(this);
    plan_ = new PlanPanel(this);
    auto scrolled = [this](QWidget* w) {
        auto* s = new QScrollArea(this);
        s->setWidget(w);
        s->setWidgetResizable(true);
        s->setFrameShape(QFrame::NoFrame);
        return s;
    };
    devicesDock_ = dock(this, tr("Devices"), QStringLiteral("devicesDock"), scrolled(devices_));
    planDock_ = dock(this, tr("Plan"), QStringLiteral("planDock"), scrolled(plan_));
    compass_ = new CompassDial(this);
    // The table tilt sits under the heading it corrects; it takes no room when there is none.
    level_ = new BubbleLevel(this);
    auto* heading = new QWidget(this);
    auto* hl = new QVBoxLayout(heading);
    hl->setContentsMargins(0, 0, 0, 0);
    hl->setSpacing(2);
    hl->addWidget(compass_, 1);
    hl->addWidget(level_);
    compassDock_ = dock(this, tr("Heading"), QStringLiteral("compassDock"), heading);
    convergence_ = new HeadingConvergencePlot(this);
    convergenceDock_ = dock(this, tr("Heading convergence"), QStringLiteral("convergenceDock"), convergence_);
    rateAngle_ = new RateAnglePlot(this);
    angleDock_ = dock(this, tr("Rate vs table angle"), QStringLiteral("angleDock"), rateAngle_);
    allan_ = new AllanPlot(this);
    allanDock_ = dock(this, tr("Allan deviation"), QStringLiteral("allanDock"), allan_);
    log_ = new QTreeWidget(this);
    log_->setColumnCount(4);
    log_->setHeaderLabels({tr("Gyro time"), tr("Kind"), tr("Position"), tr("Message")});
    log_->setRootIsDecorated(false);
    log_->setUniformRowHeights(true);
    log_->setAlternatingRowColors(true);
    log_->header()->setStretchLastSection(true);
    log_->setColumnWidth(0, 76);
    log_->setColumnWidth(1, 92); // "Schätzung", "Wiederherstellung" elide less
    log_->setColumnWidth(2, 56);
    logDock_ = dock(this, tr("Event log"), QStringLiteral("logDock"), log_);
    notes_ = new QPlainTextEdit(this);
    notes_->setPlaceholderText(tr("Operator notes: saved in the session (session.json) when the run ends."));
    notesDock_ = dock(this, tr("Notes"), QStringLiteral("notesDock"), notes_);
    // Notes typed after a run (or into a replayed session) go into its session.json a moment after the
    // last key; during a run they are written when it ends.
    auto* notesTimer = new QTimer(this);
    notesTimer->setSingleShot(true);
    notesTimer->setInterval(1500);
    connect(notes_, &QPlainTextEdit::textChanged, notesTimer, [notesTimer] { notesTimer->start(); });
    connect(notesTimer, &QTimer::timeout, this, [this] {
        if (!isRunning() && !sessionDir_.isEmpty() && hasUnsavedNotes()) {
            QString err;
            if (saveNotes(&err))
                statusBar()->showMessage(tr("Notes saved in the session."), 4000);
            else
                statusBar()->showMessage(tr("Notes not saved: %1").arg(err), 8000);
        }
    });

    // Plot names: the file names their right-click export suggests.
    rateTime_->setObjectName(QStringLiteral("rate-vs-time"));
    rateAngle_->setObjectName(QStringLiteral("rate-vs-table-angle"));
    allan_->setObjectName(QStringLiteral("allan-deviation"));
    convergence_->setObjectName(QStringLiteral("heading-convergence"));
    buildManualDock();
    addDockWidget(Qt::LeftDockWidgetArea, planDock_);
    tabifyDockWidget(planDock_, devicesDock_);
    tabifyDockWidget(devicesDock_, manualDock_);
    planDock_->raise();
    addDockWidget(Qt::RightDockWidgetArea, compassDock_);
    splitDockWidget(compassDock_, convergenceDock_, Qt::Vertical);
    addDockWidget(Qt::BottomDockWidgetArea, angleDock_);
    splitDockWidget(angleDock_, allanDock_, Qt::Horizontal);
    splitDockWidget(allanDock_, logDock_, Qt::Horizontal);
    tabifyDockWidget(logDock_, notesDock_);
    logDock_->raise();
    // The right column (heading, convergence) runs the full height: on a small screen the heading is what
    // must stay in view.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    // Status bar: state, position k/N, elapsed/remaining, sample rate, dropped frames.
    stateLabel_ = new QLabel(this);
    positionLabel_ = new QLabel(this);
    timeLabel_ = new QLabel(this);
    rateLabel_ = new QLabel(this);
    droppedLabel_ = new QLabel(this);
    for (QLabel* l : {stateLabel_, positionLabel_, timeLabel_, rateLabel_, droppedLabel_}) {
        l->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(l);
    }
    angleReadout_ = new widgets::TableAngleReadout(this);
    statusBar()->addPermanentWidget(angleReadout_);
    statusBar()->setSizeGripEnabled(true);

    connect(devices_, &DevicePanel::changed, this, [this] { updatePrediction(); });
    connect(plan_, &PlanPanel::planChanged, this, [this] {
        updatePrediction();
        updateActions();
    });
}

void MainWindow::fitToScreen() {
    // The preferred size, but never larger than the screen's available area (a 1024x600 panel, scale 2):
    // a window larger than its screen hides the heading and the status bar.
    const QScreen* sc = screen() ? screen() : QGuiApplication::primaryScreen();
    const QRect avail = sc ? sc->availableGeometry() : QRect(0, 0, 1560, 960);
    QSize want(1560, 960);
    // Window-manager frames are not known before the first show: leave room for a title bar.
    const QSize room(avail.width(), std::max(200, avail.height() - (avail.height() < 960 ? 0 : 40)));
    want = want.boundedTo(room).expandedTo(minimumSizeHint().boundedTo(room));
    resize(want);
    const QRect g(pos(), want);
    if (!avail.contains(g))
        move(avail.topLeft());
}

void MainWindow::applyDefaultDockSizes() {
    // Designed for 1560x960; scaled to the window so that the centre plot keeps about half of it.
    const double fx = std::min(1.0, width() / 1560.0), fy = std::min(1.0, height() / 960.0);
    auto sx = [fx](int v) { return static_cast<int>(v * fx); };
    auto sy = [fy](int v) { return static_cast<int>(v * fy); };
    resizeDocks({planDock_, compassDock_}, {sx(390), sx(400)}, Qt::Horizontal);
    resizeDocks({compassDock_, convergenceDock_}, {sy(300), sy(420)}, Qt::Vertical);
    if (width() < kCompactWidth || height() < kCompactHeight) {
        // A small screen: three plots side by side would each be too small to read, so the bottom row is
        // one set of tabs (rate vs angle, Allan, log, notes) with the whole width.
        tabifyDockWidget(angleDock_, allanDock_);
        tabifyDockWidget(allanDock_, logDock_);
        tabifyDockWidget(logDock_, notesDock_);
        (live_->isStaticPlan() ? allanDock_ : angleDock_)->raise();
        resizeDocks({angleDock_}, {sy(400)}, Qt::Vertical);
        return;
    }
    resizeDocks({angleDock_}, {sy(330)}, Qt::Vertical);
    resizeDocks({angleDock_, allanDock_, logDock_}, {sx(420), sx(420), sx(300)}, Qt::Horizontal);
}

void MainWindow::resetLayout() {
    restoreState(defaultState_);
    for (QDockWidget* d : findChildren<QDockWidget*>())
        if (d->isFloating())
            d->setFloating(false);
    setWindowState(windowState() & ~(Qt::WindowMaximized | Qt::WindowFullScreen));
    fitToScreen();
    applyDefaultDockSizes();
    fitToScreen(); // again: the small-screen tabs make the window's minimum smaller
    if (live_->isStaticPlan())
        showAllanView();
}

void MainWindow::showWarning(const QString& text) {
    warning_ = text;
    noHeadingShown_ = false;
    banner_->setText(text.isEmpty() ? QString() : tr("⚠ Affects the result: %1").arg(text));
    banner_->setToolTip(text);
    banner_->setVisible(!text.isEmpty());
    compass_->setCaveat(text.isEmpty() ? QString() : tr("see the warning above the plot"));
    compass_->setToolTip(text);
}

// The run's result is "no heading" (no Earth-rate signal, a latitude the amplitude contradicts, a ratio
// outside [-1, 1]): the same banner, with the reason, and the compass says it where the heading would be.
void MainWindow::showNoHeading(const QString& reason) {
    warning_ = tr("No heading: %1").arg(reason);
    noHeadingShown_ = true;
    banner_->setText(QStringLiteral("⚠ ") + warning_);
    banner_->setToolTip(reason);
    banner_->setVisible(true);
    compass_->setNoHeadingText(tr("No heading"), reason);
    compass_->setToolTip(reason);
}

void MainWindow::showAllanView() {
    allanDock_->show();
    allanDock_->raise();
    // A static run has no positions: its rate-vs-angle view would only take room (View menu brings it back).
    if (live_->isStaticPlan())
        angleDock_->hide();
    // Give the Allan plot the room of the bottom row.
    resizeDocks({angleDock_, allanDock_, logDock_}, {260, 760, 260}, Qt::Horizontal);
}

void MainWindow::saveSettings() {
    QSettings s;
    devices_->saveSettings(s);
    plan_->saveSettings(s);
}

void MainWindow::loadSettings() {
    QSettings s;
    devices_->loadSettings(s);
    plan_->loadSettings(s);
}

bool MainWindow::saveScreenshot(const QString& file) {
    // Draw pending plot updates first, so the picture shows what the data says now.
    for (auto* p : findChildren<widgets::PlotWidget*>())
        p->replotNow();
    return grab().save(file, "PNG");
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (isRunning() &&
        QMessageBox::question(this, tr("Quit"),
                              tr("A run is going. Abort it and quit? The data so far is kept.")) !=
            QMessageBox::Yes) {
        event->ignore();
        return;
    }
    if (!isRunning() && hasUnsavedNotes()) {
        QString err;
        if (!saveNotes(&err)) {
            const auto answer = QMessageBox::question(
                this, tr("Quit"), tr("The notes could not be saved (%1). Quit and lose them?").arg(err),
                QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
            if (answer != QMessageBox::Yes) {
                event->ignore();
                return;
            }
        }
    }
    if (isRunning())
        experiment_->abort(tr("window closed"));
    saveSettings();
    saveLayout();
    event->accept();
}

void MainWindow::restoreLayout() {
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    // A layout remembered on a larger screen (or at another scale) must still fit this one.
    const QScreen* sc = screen();
    if (sc && !sc->availableGeometry().contains(frameGeometry()))
        fitToScreen();
}

void MainWindow::saveLayout() {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
}
