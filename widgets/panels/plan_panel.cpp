#include "widgets/panels/plan_panel.h"
#include "widgets/panels/plan_summary.h"
#include "widgets/plots/prediction_plot.h"

#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/planner.h"
#include "widgets/i18n/plan_text.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace northseek::widgets {

namespace {
QDoubleSpinBox* seconds(QWidget* parent, double max) {
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(0.0, max);
    s->setDecimals(1);
    s->setSuffix(QObject::tr(" s"));
    return s;
}
// Move time the planner adds per position change on top of the settle time (a table at ~30 deg/s).
constexpr double kMoveAllowanceS = 3.0;

QString formatDuration(double s) {
    if (!std::isfinite(s))
        return QStringLiteral("∞");
    const long total = std::lround(s);
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg((total / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

QString planAboutText(const experiment::Plan& p) {
    QStringList lines;
    if (!p.description.isEmpty())
        lines << planText(p.description); // a preset's words in the UI language, a user's own as written
    for (const QString& c : planCaveats(p))
        lines << QStringLiteral("⚠ ") + c;
    return lines.join(QLatin1Char('\n'));
}
} // namespace

PlanPanel::PlanPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    // A replayed session's plan, above today's (hidden otherwise).
    auto* sessionBox = new QGroupBox(tr("Plan of the replayed session"), this);
    sessionBox->setStyleSheet(QStringLiteral("QGroupBox { font-weight: bold; }"));
    auto* sl = new QVBoxLayout(sessionBox);
    sessionText_ = new QLabel(sessionBox);
    sessionText_->setWordWrap(true);
    sessionText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sessionText_->setStyleSheet(QStringLiteral("font-weight: normal;"));
    sl->addWidget(sessionText_);
    sessionBox_ = sessionBox;
    sessionBox_->hide();
    layout->addWidget(sessionBox_);
    auto* presetRow = new QHBoxLayout;
    preset_ = new QComboBox(this);
    preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    preset_->setMinimumContentsLength(12);
    for (const experiment::PlanPreset& p : experiment::planPresets())
        preset_->addItem(p.plan.name.isEmpty() ? p.id : p.plan.name, p.id);
    preset_->addItem(tr("Custom"), QString());
    auto* load = new QToolButton(this);
    load->setText(tr("Open…"));
    load->setToolTip(tr("Load a plan JSON file"));
    auto* save = new QToolButton(this);
    save->setText(tr("Save…"));
    save->setToolTip(tr("Save this plan as JSON"));
    presetRow->addWidget(preset_, 1);
    presetRow->addWidget(load);
    presetRow->addWidget(save);
    layout->addLayout(presetRow);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    name_ = new QLineEdit(this);
    scheme_ = new QComboBox(this);
    scheme_->addItem(tr("Positions"), QStringLiteral("positions"));
    scheme_->addItem(tr("Continuous rotation"), QStringLiteral("continuous"));
    scheme_->addItem(tr("Static (Allan)"), QStringLiteral("static"));
    positions_ = new QLineEdit(this);
    positions_->setPlaceholderText(tr("e.g. 0, 90, 180, 270"));
    dwell_ = seconds(this, 1e6);
    settle_ = seconds(this, 1e5);
    sweeps_ = new QSpinBox(this);
    sweeps_->setRange(1, 1000);
    order_ = new QComboBox(this);
    order_->addItem(tr("Forward"), QStringLiteral("forward"));
    order_->addItem(tr("Forward then back"), QStringLiteral("forward-back"));
    rate_ = new QDoubleSpinBox(this);
    rate_->setRange(-360.0, 360.0);
    rate_->setDecimals(2);
    rate_->setSuffix(tr(" °/s"));
    revs_ = new QDoubleSpinBox(this);
    revs_->setRange(0.0, 1e5);
    revs_->setDecimals(1);
    duration_ = seconds(this, 1e7);
    warmup_ = seconds(this, 1e6);
    target_ = new QDoubleSpinBox(this);
    target_->setRange(0.0, 90.0);
    target_->setDecimals(2);
    target_->setSuffix(QStringLiteral(" °"));
    target_->setSpecialValueText(tr("run the whole plan"));
    target_->setToolTip(tr("Stop early once the live 1σ reaches this."));
    settleDetect_ = new QCheckBox(tr("End settling once the rate is steady"), this);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Scheme:"), scheme_);
    form->addRow(tr("Positions (°):"), positions_);
    form->addRow(tr("Dwell per position:"), dwell_);
    form->addRow(tr("Settle after move:"), settle_);
    form->addRow(tr("Sweeps:"), sweeps_);
    form->addRow(tr("Order:"), order_);
    form->addRow(tr("Rotation rate:"), rate_);
    form->addRow(tr("Revolutions:"), revs_);
    form->addRow(tr("Duration:"), duration_);
    form->addRow(tr("Warm-up:"), warmup_);
    form->addRow(tr("Stop at σ:"), target_);
    form->addRow(QString(), settleDetect_);
    layout->addLayout(form);

    about_ = new QLabel(this); // the plan's description and caveats: what its result can and cannot say
    about_->setWordWrap(true);
    about_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(about_);

    errorLabel_ = new QLabel(this);
    errorLabel_->setWordWrap(true);
    errorLabel_->setStyleSheet(QStringLiteral("color: #d03030; font-weight: bold;"));
    layout->addWidget(errorLabel_);

    auto* site = new QFormLayout;
    latitude_ = new QDoubleSpinBox(this);
    latitude_->setRange(-northfinding::kMaxAbsLatitudeDeg, northfinding::kMaxAbsLatitudeDeg);
    latitude_->setDecimals(4);
    latitude_->setSuffix(tr(" ° N"));
    latitude_->setValue(29.5);
    latitude_->setToolTip(tr("Site latitude, north positive."));
    auto* outRow = new QHBoxLayout;
    outDir_ = new QLineEdit(this);
    outDir_->setText(QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
                         .filePath(QStringLiteral("sessions")));
    auto* browse = new QToolButton(this);
    browse->setText(tr("…"));
    browse->setToolTip(tr("Choose the folder sessions are recorded into"));
    outRow->addWidget(outDir_, 1);
    outRow->addWidget(browse);
    site->addRow(tr("Latitude:"), latitude_);
    site->addRow(tr("Record into:"), outRow);
    layout->addLayout(site);

    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    prediction_ = new PredictionPlot(this);
    layout->addWidget(prediction_, 1);

    connect(preset_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        const QString id = preset_->itemData(i).toString();
        if (id.isEmpty() || loading_)
            return;
        QString err;
        loadPlanFile(id, &err);
    });
    connect(load, &QToolButton::clicked, this, [this] {
        const QString f =
            QFileDialog::getOpenFileName(this, tr("Open plan"), QString(), tr("Plans (*.json)"));
        if (f.isEmpty())
            return;
        QString err;
        if (!loadPlanFile(f, &err))
            errorLabel_->setText(err);
    });
    connect(save, &QToolButton::clicked, this, [this] {
        const auto p = plan();
        if (!p)
            return;
        const QString f = QFileDialog::getSaveFileName(
            this, tr("Save plan"), p->name + QStringLiteral(".json"), tr("Plans (*.json)"));
        if (f.isEmpty())
            return;
        QFile out(f);
        if (out.open(QIODevice::WriteOnly | QIODevice::Truncate))
            out.write(QJsonDocument(experiment::planToJson(*p)).toJson());
        else
            errorLabel_->setText(tr("Could not write %1: %2").arg(f, out.errorString()));
    });
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString d =
            QFileDialog::getExistingDirectory(this, tr("Record sessions into"), outDir_->text());
        if (!d.isEmpty())
            outDir_->setText(d);
    });
    auto edited = [this] {
        if (loading_)
            return;
        if (preset_->currentIndex() != preset_->count() - 1) {
            const QSignalBlocker b(preset_);
            preset_->setCurrentIndex(preset_->count() - 1); // edited: now a custom plan
        }
        description_.clear(); // it described the plan as loaded ("30 min each"), not this one
        revalidate();
    };
    for (QLineEdit* e : {name_, positions_})
        connect(e, &QLineEdit::textChanged, this, edited);
    for (QComboBox* c : {scheme_, order_})
        connect(c, qOverload<int>(&QComboBox::currentIndexChanged), this, edited);
    for (QDoubleSpinBox* s : {dwell_, settle_, rate_, revs_, duration_, warmup_, target_})
        connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, edited);
    connect(sweeps_, qOverload<int>(&QSpinBox::valueChanged), this, edited);
    connect(settleDetect_, &QCheckBox::toggled, this, edited);
    connect(latitude_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { revalidate(); });

    if (preset_->count() > 1) {
        QString err;
        const int four = preset_->findData(QStringLiteral("four-position"));
        loadPlanFile(preset_->itemData(four >= 0 ? four : 0).toString(), &err);
    } else {
        revalidate();
    }
}

experiment::PlanResult PlanPanel::parseFields() const {
    QJsonObject o;
    o.insert(QStringLiteral("name"), name_->text());
    if (!description_.isEmpty())
        o.insert(QStringLiteral("description"), description_);
    const QString scheme = scheme_->currentData().toString();
    o.insert(QStringLiteral("scheme"), scheme);
    o.insert(QStringLiteral("settle_s"), settle_->value());
    o.insert(QStringLiteral("warmup_s"), warmup_->value());
    if (scheme == QLatin1String("positions")) {
        QJsonArray a;
        for (const QString& part :
             positions_->text().split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double v = QLocale::c().toDouble(part, &ok);
            if (!ok) {
                experiment::PlanResult bad;
                bad.error =
                    tr("Positions: \"%1\" is not a number (write angles in degrees, separated by commas).")
                        .arg(part);
                return bad;
            }
            a.append(v);
        }
        o.insert(QStringLiteral("positions_deg"), a);
        o.insert(QStringLiteral("dwell_s"), dwell_->value());
        o.insert(QStringLiteral("sweeps"), sweeps_->value());
        o.insert(QStringLiteral("order"), order_->currentData().toString());
        o.insert(QStringLiteral("target_sigma_deg"), target_->value());
        o.insert(QStringLiteral("settle_detect"), settleDetect_->isChecked());
    } else if (scheme == QLatin1String("continuous")) {
        o.insert(QStringLiteral("rate_dps"), rate_->value());
        o.insert(QStringLiteral("revolutions"), revs_->value());
    } else {
        o.insert(QStringLiteral("duration_s"), duration_->value());
    }
    return experiment::parsePlan(o);
}

std::optional<experiment::Plan> PlanPanel::plan() const {
    if (!error_.isEmpty())
        return std::nullopt;
    return parseFields().plan;
}

void PlanPanel::revalidate() {
    updateEnabled();
    const experiment::PlanResult r = parseFields();
    error_ = r ? QString() : r.error;
    const std::string lat = northfinding::validateLatitude(latitude_->value());
    if (error_.isEmpty() && !lat.empty())
        error_ = QString::fromStdString(lat);
    errorLabel_->setText(error_);
    errorLabel_->setVisible(!error_.isEmpty());
    updateAbout();
    updatePrediction();
    emit planChanged();
}

void PlanPanel::updateAbout() {
    const experiment::PlanResult r = parseFields();
    about_->setText(r ? planAboutText(*r.plan) : QString());
    about_->setVisible(!about_->text().isEmpty());
}

QString PlanPanel::aboutText() const {
    return about_->isVisibleTo(this) ? about_->text() : QString();
}

void PlanPanel::setSessionPlan(const std::optional<experiment::Plan>& p, double latitudeDeg) {
    if (!p) {
        sessionText_->clear();
        sessionBox_->hide();
        return;
    }
    QStringList lines;
    lines << (p->name.isEmpty() ? tr("(no name)") : planText(p->name)) << planShapeText(*p);
    if (std::isfinite(latitudeDeg))
        lines << tr("Latitude: %1° N").arg(QLocale().toString(latitudeDeg, 'f', 4));
    if (const QString about = planAboutText(*p); !about.isEmpty())
        lines << about;
    sessionText_->setText(lines.join(QLatin1Char('\n')));
    sessionBox_->show();
}

QString PlanPanel::sessionPlanText() const {
    return sessionBox_->isVisibleTo(this) ? sessionText_->text() : QString();
}

void PlanPanel::updateEnabled() {
    const QString s = scheme_->currentData().toString();
    const bool pos = s == QLatin1String("positions"), cont = s == QLatin1String("continuous");
    for (QWidget* w : {static_cast<QWidget*>(positions_), static_cast<QWidget*>(dwell_),
                       static_cast<QWidget*>(sweeps_), static_cast<QWidget*>(order_),
                       static_cast<QWidget*>(target_), static_cast<QWidget*>(settleDetect_)})
        w->setEnabled(pos);
    rate_->setEnabled(cont);
    revs_->setEnabled(cont);
    duration_->setEnabled(s == QLatin1String("static"));
}

void PlanPanel::fieldsFromPlan(const experiment::Plan& p) {
    loading_ = true;
    name_->setText(p.name);
    description_ = p.description;
    scheme_->setCurrentIndex(scheme_->findData(experiment::schemeName(p.scheme)));
    QStringList pos;
    for (double a : p.positions_deg)
        pos << QString::number(a, 'g', 10);
    positions_->setText(pos.join(QStringLiteral(", ")));
    dwell_->setValue(p.dwell_s);
    settle_->setValue(p.settle_s);
    sweeps_->setValue(p.sweeps);
    order_->setCurrentIndex(order_->findData(experiment::orderName(p.order)));
    rate_->setValue(p.rate_dps);
    revs_->setValue(p.revolutions);
    duration_->setValue(p.duration_s);
    warmup_->setValue(p.warmup_s);
    target_->setValue(p.target_sigma_deg);
    settleDetect_->setChecked(p.settle_detect);
    loading_ = false;
}

void PlanPanel::setPlan(const experiment::Plan& p) {
    fieldsFromPlan(p);
    {
        const QSignalBlocker b(preset_);
        preset_->setCurrentIndex(preset_->count() - 1);
    }
    revalidate();
}

bool PlanPanel::loadPlanFile(const QString& fileOrPreset, QString* error) {
    const experiment::PlanResult r = experiment::loadPlanFileOrPreset(fileOrPreset);
    if (!r) {
        if (error)
            *error = r.error;
        return false;
    }
    fieldsFromPlan(*r.plan);
    {
        const QSignalBlocker b(preset_);
        const int i = preset_->findData(fileOrPreset);
        preset_->setCurrentIndex(i >= 0 ? i : preset_->count() - 1);
    }
    revalidate();
    return true;
}

QString PlanPanel::presetId() const {
    return preset_->currentData().toString();
}
double PlanPanel::latitudeDeg() const {
    return latitude_->value();
}
void PlanPanel::setLatitudeDeg(double deg) {
    latitude_->setValue(deg);
}
QString PlanPanel::outputDir() const {
    return outDir_->text().trimmed();
}
void PlanPanel::setOutputDir(const QString& dir) {
    outDir_->setText(dir);
}

void PlanPanel::setGyroAxes(int axes) {
    axes_ = std::max(1, axes);
    updatePrediction();
}

QString PlanPanel::summaryText() const {
    return summary_->text();
}

void PlanPanel::setNoiseModel(const NoiseModel& noise, const QString& sensorName) {
    noise_ = noise;
    sensorName_ = sensorName;
    updatePrediction();
}

double PlanPanel::predictionTargetDeg() const {
    return target_->value() > 0.0 ? target_->value() : 1.0;
}

void PlanPanel::updatePrediction() {
    predT_.clear();
    predSigma_.clear();
    predEnd_ = 0.0;
    timeToTarget_ = 0.0;
    planTotal_ = 0.0;
    predAxes_ = 1;
    const auto p = plan();
    if (!p) {
        summary_->setText(QString());
        prediction_->clear();
        return;
    }
    const std::vector<experiment::PlanStep> steps = experiment::planSteps(*p);
    planTotal_ = experiment::planGyroTimeS(*p) + (p->scheme == experiment::Scheme::Positions
                                                      ? kMoveAllowanceS * static_cast<double>(steps.size())
                                                      : 0.0);
    if (p->scheme == experiment::Scheme::Static) {
        summary_->setText(tr("Static recording of %1 (h:mm:ss) for the Allan deviation: no heading.")
                              .arg(formatDuration(planTotal_)));
        prediction_->clear();
        prediction_->setPlanEnd(planTotal_);
        return;
    }
    northfinding::SchemeParameters sp;
    if (p->scheme == experiment::Scheme::Continuous) {
        sp.scheme = northfinding::Scheme::Continuous;
        sp.rotation_rate_dps = p->rate_dps;
        sp.overhead_s = p->settle_s;
    } else {
        const int n = static_cast<int>(p->positions_deg.size());
        sp.scheme = n == 2                     ? northfinding::Scheme::TwoPosition
                    : n == 4 && p->sweeps == 1 ? northfinding::Scheme::FourPosition
                                               : northfinding::Scheme::NPosition;
        sp.positions = n;
        sp.sweeps = p->sweeps * (p->order == experiment::Order::ForwardBack ? 2 : 1);
        sp.overhead_s = p->settle_s + kMoveAllowanceS;
    }
    northfinding::PlanRequest req;
    req.noise = noise_;
    req.latitude_deg = latitude_->value();
    req.target_deg = predictionTargetDeg();
    req.time_s = planTotal_;
    req.axes = axes_;
    const northfinding::PlanPrediction pred = northfinding::predictScheme(sp, req);
    predAxes_ = pred.axes;
    predT_ = pred.time_s;
    predSigma_ = pred.sigma_deg;
    predEnd_ = pred.sigma_deg_at_time;
    timeToTarget_ = pred.time_to_target_s;
    prediction_->setPrediction(predT_, predSigma_);
    prediction_->setTarget(req.target_deg);
    prediction_->setPlanEnd(planTotal_);
    // The planner names its method in English ("closed form" | "covariance model"); shown translated.
    const QString method = pred.method == "closed form"        ? tr("closed form")
                           : pred.method == "covariance model" ? tr("covariance model")
                                                               : QString::fromStdString(pred.method);
    const QLocale l;
    const QString target = l.toString(req.target_deg, 'g', 3);
    summary_->setText(
        std::isfinite(timeToTarget_)
            ? tr("Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); %5° needs %6.")
                  .arg(sensorName_, method,
                       std::isfinite(predEnd_) ? l.toString(predEnd_, 'f', 2) : QStringLiteral("∞"),
                       formatDuration(planTotal_), target, formatDuration(timeToTarget_))
            : tr("Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); this plan never reaches %5°.")
                  .arg(sensorName_, method,
                       std::isfinite(predEnd_) ? l.toString(predEnd_, 'f', 2) : QStringLiteral("∞"),
                       formatDuration(planTotal_), target));
    // The axes the figure assumes: with two of equal noise sigma is 1/sqrt(2) of one axis' (METHOD.md 3.10).
    const QString axesLine =
        pred.axes >= 2 ? tr("Assumes %1 horizontal gyro axes fused (x and y).").arg(pred.axes)
        : axes_ >= 2   ? tr("Assumes the x axis alone: this plan's estimator uses one of the %1 horizontal "
                              "gyro axes.")
                           .arg(axes_)
                     : tr("Assumes one gyro axis.");
    summary_->setText(summary_->text() + QLatin1Char(' ') + axesLine);
}

void PlanPanel::setEditable(bool editable) {
    for (QWidget* w : findChildren<QWidget*>())
        if (w != prediction_ && !prediction_->isAncestorOf(w) && w != summary_ && w != errorLabel_)
            w->setEnabled(editable);
    if (editable)
        updateEnabled();
}

void PlanPanel::saveSettings(QSettings& s) const {
    s.beginGroup(QStringLiteral("plan"));
    s.setValue(QStringLiteral("preset"), presetId());
    if (const auto p = plan())
        s.setValue(
            QStringLiteral("json"),
            QString::fromUtf8(QJsonDocument(experiment::planToJson(*p)).toJson(QJsonDocument::Compact)));
    s.setValue(QStringLiteral("latitude"), latitude_->value());
    s.setValue(QStringLiteral("outDir"), outputDir());
    s.endGroup();
}

void PlanPanel::loadSettings(QSettings& s) {
    s.beginGroup(QStringLiteral("plan"));
    const QString preset = s.value(QStringLiteral("preset")).toString();
    const QByteArray json = s.value(QStringLiteral("json")).toString().toUtf8();
    latitude_->setValue(s.value(QStringLiteral("latitude"), latitude_->value()).toDouble());
    if (s.contains(QStringLiteral("outDir")))
        outDir_->setText(s.value(QStringLiteral("outDir")).toString());
    s.endGroup();
    QString err;
    if (!preset.isEmpty() && loadPlanFile(preset, &err))
        return;
    if (!json.isEmpty()) {
        const experiment::PlanResult r = experiment::parsePlan(json);
        if (r)
            setPlan(*r.plan);
    }
}

} // namespace northseek::widgets
