// The window's construction: the centre plot with its trace switches, the docks and their default layout,
// the status bar, and what is remembered between sessions (settings, geometry, dock state).
#include "app/gui/main_window.h"

#include "core/live/live_view.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/allan_plot.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTreeWidget>
#include <QVBoxLayout>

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
    resize(1560, 960);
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
    auto* hint = new QLabel(tr("Wheel: zoom time · drag: pan · double-click: all"), centre);
    hint->setEnabled(false);
    toggles->addWidget(hint);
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
    compassDock_ = dock(this, tr("Heading"), QStringLiteral("compassDock"), compass_);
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
    log_->setColumnWidth(1, 68);
    log_->setColumnWidth(2, 56);
    logDock_ = dock(this, tr("Event log"), QStringLiteral("logDock"), log_);
    notes_ = new QPlainTextEdit(this);
    notes_->setPlaceholderText(tr("Operator notes: saved in the session (session.json) when the run ends."));
    notesDock_ = dock(this, tr("Notes"), QStringLiteral("notesDock"), notes_);

    addDockWidget(Qt::LeftDockWidgetArea, planDock_);
    tabifyDockWidget(planDock_, devicesDock_);
    planDock_->raise();
    addDockWidget(Qt::RightDockWidgetArea, compassDock_);
    splitDockWidget(compassDock_, convergenceDock_, Qt::Vertical);
    addDockWidget(Qt::BottomDockWidgetArea, angleDock_);
    splitDockWidget(angleDock_, allanDock_, Qt::Horizontal);
    splitDockWidget(allanDock_, logDock_, Qt::Horizontal);
    tabifyDockWidget(logDock_, notesDock_);
    logDock_->raise();
    resizeDocks({planDock_, compassDock_}, {390, 400}, Qt::Horizontal);
    resizeDocks({compassDock_, convergenceDock_}, {300, 420}, Qt::Vertical);
    resizeDocks({angleDock_}, {330}, Qt::Vertical);
    resizeDocks({angleDock_, allanDock_, logDock_}, {420, 420, 300}, Qt::Horizontal);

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
    statusBar()->setSizeGripEnabled(true);

    connect(devices_, &DevicePanel::changed, this, [this] { updatePrediction(); });
    connect(plan_, &PlanPanel::planChanged, this, [this] {
        updatePrediction();
        updateActions();
    });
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
}

void MainWindow::saveLayout() {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
}
