#pragma once
// The plan panel: a preset from :/plans/ or a file, every field editable and validated by the same parser the
// CLI uses (one-line errors), the site latitude, the session folder, and the planner's predicted sigma
// against time and the time to target for this plan and the chosen sensor.
#include "core/experiment/plan.h"
#include "core/math/noise_model.h"

#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSettings;
class QSpinBox;

namespace northseek::widgets {

class PredictionPlot;

class PlanPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlanPanel(QWidget* parent = nullptr);

    // The plan as edited; nullopt when invalid (error() says why, in one line).
    std::optional<experiment::Plan> plan() const;
    QString error() const { return error_; }
    void setPlan(const experiment::Plan& plan);
    bool loadPlanFile(const QString& fileOrPreset, QString* error); // a file, resource path or preset id
    QString presetId() const; // the preset chosen, "" for a custom or loaded plan

    double latitudeDeg() const;
    void setLatitudeDeg(double deg);
    QString outputDir() const;
    void setOutputDir(const QString& dir);

    // Sensor noise for the prediction.
    void setNoiseModel(const NoiseModel& noise, const QString& sensorName);
    // The horizontal gyro axes the gyro gives (issue 17): 1, or 2 for a three-axis IMU (x and y; z is
    // vertical). The prediction fuses as many as the plan's estimator does (predictionAxes(): the joint fit
    // of four- and N-position plans takes both, two-position and continuous only x) and says so.
    void setGyroAxes(int axes);
    int gyroAxes() const { return axes_; }
    int predictionAxes() const { return predAxes_; }
    QString summaryText() const; // the prediction's sentence as shown
    // The prediction for the current plan (empty for a static plan or an invalid one).
    const std::vector<double>& predictedTimeS() const { return predT_; }
    const std::vector<double>& predictedSigmaDeg() const { return predSigma_; }
    double predictedSigmaAtEndDeg() const { return predEnd_; }
    double predictionTargetDeg() const;
    double timeToTargetS() const { return timeToTarget_; }
    double planTotalTimeS() const { return planTotal_; }

    void setEditable(bool editable);

    // A replayed session: the plan it was recorded with (name, shape, description, caveats) and its latitude,
    // shown read-only above today's plan, which stays for the next run. nullopt hides it again.
    void setSessionPlan(const std::optional<experiment::Plan>& plan, double latitudeDeg);
    QString sessionPlanText() const; // what that box shows ("" when hidden)
    QString aboutText() const;       // today's plan: its description and caveats as shown
    void saveSettings(QSettings& settings) const;
    void loadSettings(QSettings& settings);

signals:
    void planChanged();

private:
    experiment::PlanResult parseFields() const;
    void fieldsFromPlan(const experiment::Plan& p);
    void revalidate();
    void updatePrediction();
    void updateEnabled();
    void updateAbout(); // today's plan's description and caveats

    QComboBox* preset_ = nullptr;
    QLineEdit *name_ = nullptr, *positions_ = nullptr, *outDir_ = nullptr;
    QComboBox *scheme_ = nullptr, *order_ = nullptr;
    QDoubleSpinBox *dwell_ = nullptr, *settle_ = nullptr, *rate_ = nullptr, *revs_ = nullptr,
                   *duration_ = nullptr, *warmup_ = nullptr, *target_ = nullptr, *latitude_ = nullptr;
    QSpinBox* sweeps_ = nullptr;
    QCheckBox* settleDetect_ = nullptr;
    QLabel *errorLabel_ = nullptr, *summary_ = nullptr, *about_ = nullptr, *sessionText_ = nullptr;
    QWidget* sessionBox_ = nullptr;
    PredictionPlot* prediction_ = nullptr;
    QString description_;
    QString error_;
    bool loading_ = false;
    NoiseModel noise_;
    QString sensorName_;
    int axes_ = 1, predAxes_ = 1;
    std::vector<double> predT_, predSigma_;
    double predEnd_ = 0.0, timeToTarget_ = 0.0, planTotal_ = 0.0;
};

} // namespace northseek::widgets
