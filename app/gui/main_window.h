#pragma once
// The bench operator's window: device and plan panels, run controls, the live plots (rate vs time, rate vs
// table angle, Allan deviation, heading convergence, compass), the event log and operator notes, in docks
// whose layout is remembered. It is a view of a LiveView (core/live), which derives what is shown from the
// stream; a live run (Experiment) and a replayed session (Replay) are both bound to it as one StreamSource,
// so both look the same.
//   main_window.cpp       construction, docks, layout, settings
//   main_window_menus.cpp menus, actions, recent sessions
//   main_window_run.cpp   start / pause / abort, open session, re-analysis, export, notes
//   main_window_view.cpp  drawing LiveView's signals into the widgets and the status bar
//   main_window_manual.cpp manual control and the serial consoles between runs, logged into the session
#include "core/experiment/experiment.h"
#include "core/experiment/replay.h"
#include "core/math/noise_model.h"
#include "core/stream/heading_estimate.h"

#include <QJsonObject>
#include <QMainWindow>

#include <memory>
#include <optional>

class ManualViewer;
class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QTreeWidget;

namespace northseek::live {
class LiveView;
}
namespace northseek::widgets {
class AllanPlot;
class BubbleLevel;
class CompassDial;
class DevicePanel;
class HeadingConvergencePlot;
class ManualControl;
class PlanPanel;
class RateAnglePlot;
class RateTimePlot;
class SerialConsole;
class TableAngleReadout;
} // namespace northseek::widgets

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // Below this window size the default layout puts the bottom plots into one set of tabs.
    static constexpr int kCompactWidth = 1280, kCompactHeight = 800;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Grabs the window as it is on screen and writes a PNG. False when the file cannot be written.
    bool saveScreenshot(const QString& file);

    // What the command line (and tests) drive.
    void setSimulated(bool simulated);
    void setAccel(double accel);
    bool loadPlan(const QString& fileOrPreset, QString* error);
    bool startRun(QString* error = nullptr);
    void pauseRun();
    void resumeRun();
    void abortRun(bool confirm = false);
    bool openSession(const QString& path, QString* error);
    void showAllanView();
    ManualViewer* showManual(); // Help > Manual: README and docs/, embedded

    bool isRunning() const;
    bool hasResult() const { return lastEstimate_.valid; }
    northseek::HeadingEstimate lastEstimate() const { return lastEstimate_; }
    QString
    stateText() const; // the sequencer's state name ("dwelling", "done"), or "replay", "done (replay)"
    static QString stateDisplayName(const QString& state); // the same, translated
    QString sessionDir() const { return sessionDir_; }
    QStringList recentSessions() const;

    northseek::widgets::DevicePanel* devicePanel() const { return devices_; }
    northseek::widgets::PlanPanel* planPanel() const { return plan_; }
    northseek::widgets::CompassDial* compass() const { return compass_; }
    // The table tilt under the compass (issue 17): hidden unless the estimate has accelerometers' tilt.
    northseek::widgets::BubbleLevel* bubbleLevel() const { return level_; }
    northseek::widgets::RateTimePlot* rateTimePlot() const { return rateTime_; }
    northseek::widgets::RateAnglePlot* rateAnglePlot() const { return rateAngle_; }
    northseek::widgets::AllanPlot* allanPlot() const { return allan_; }
    northseek::widgets::HeadingConvergencePlot* convergencePlot() const { return convergence_; }
    QPlainTextEdit* notes() const { return notes_; }
    northseek::widgets::ManualControl* manualControl() const { return manual_; }
    northseek::widgets::SerialConsole* console(const QString& device) const; // "turntable" | "gyro"
    // Manual moves and console traffic since the last Start, which the next session's events.csv receives
    // at its start ("before the run: …"): what was done to the devices belongs to the record.
    QStringList pendingDeviceLog() const { return pendingDeviceLog_; }

    void saveSettings();
    void loadSettings();

    // The dock layout the window starts with, scaled to the screen it is on (View > Reset layout).
    void resetLayout();
    // The warning that changes the result, as the banner and the heading caveat show it ("" when none); when
    // the run gave no heading, "No heading: <reason>".
    QString resultWarning() const { return warning_; }
    // Notes typed since they were last written into the session's session.json.
    bool hasUnsavedNotes() const;
    // Writes the notes into session.json now; false (and *error) when there is no session or it fails.
    bool saveNotes(QString* error = nullptr);
    // Analysis > Save noise model as sensor file: the Allan fit of this run as a sensor JSON (FILES.md),
    // then chosen as the gyro's sensor in the Devices panel, so the next run and the planner use it. false
    // and *error when there is no fit or the file cannot be written or read back.
    bool saveSensorFile(const QString& path, QString* error = nullptr);
    // The event kind as the log shows it, in the UI language (events.csv keeps the English name).
    static QString eventKindDisplayName(northseek::stream::EventKind kind);

signals:
    void runFinished(const QString& state, const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override; // QEvent::LanguageChange -> retranslateUi()

private:
    void buildUi();
    void buildMenus();
    void retranslateUi(); // the window's texts in the language just switched to (main_window_language.cpp)
    // Clears the views and starts the live-view model on a new run of `plan`.
    void resetViews(const northseek::experiment::Plan& plan, double latitudeDeg,
                    const std::optional<northseek::NoiseModel>& noise, bool replay);
    void bindLiveView(); // LiveView's signals -> the widgets (once, in the constructor)
    void updateActions();
    void updatePrediction();
    void addRecent(const QString& dir);
    void rebuildRecentMenu();
    void saveNotesToSession();
    void reanalyze(const QString& method);
    void exportReport();
    void logEvent(const northseek::stream::Event& e);
    void logInfo(northseek::stream::EventKind kind, const QString& message);
    void restoreLayout();
    void saveLayout();
    void fitToScreen();                                  // no larger than the available screen, and on it
    void applyDefaultDockSizes();                        // the default split, scaled to the window's size
    void showWarning(const QString& text);               // banner + heading caveat; "" hides them
    void showNoHeading(const QString& reason);           // banner + the compass: the run gave no heading
    void showSessionDevices(const QJsonObject& session); // the Devices panel of a replayed session

    // Manual control and consoles (main_window_manual.cpp).
    void buildManualDock();
    void syncManualTargets();      // the Devices panel's ports and settings
    void setManualAvailable(bool); // locked while a run holds the ports
    void logDeviceAction(const QString& line);
    void writeDeviceLogInto(northseek::experiment::Experiment* x); // pendingDeviceLog_ -> its events

    // Drawing what LiveView derived (main_window_view.cpp).
    void showEstimate(const northseek::HeadingEstimate& e);
    void showProgress(int position, int count, double elapsedS, double remainingS);
    void showState(const QString& state);
    void onFinished(const QString& state, const QString& message);

    northseek::widgets::DevicePanel* devices_ = nullptr;
    northseek::widgets::PlanPanel* plan_ = nullptr;
    northseek::widgets::RateTimePlot* rateTime_ = nullptr;
    northseek::widgets::RateAnglePlot* rateAngle_ = nullptr;
    northseek::widgets::AllanPlot* allan_ = nullptr;
    northseek::widgets::HeadingConvergencePlot* convergence_ = nullptr;
    northseek::widgets::CompassDial* compass_ = nullptr;
    northseek::widgets::BubbleLevel* level_ = nullptr;
    QTreeWidget* log_ = nullptr;
    QPlainTextEdit* notes_ = nullptr;
    QDockWidget *devicesDock_ = nullptr, *planDock_ = nullptr, *compassDock_ = nullptr,
                *convergenceDock_ = nullptr, *angleDock_ = nullptr, *allanDock_ = nullptr,
                *logDock_ = nullptr, *notesDock_ = nullptr, *manualDock_ = nullptr;
    northseek::widgets::ManualControl* manual_ = nullptr;
    northseek::widgets::SerialConsole *tableConsole_ = nullptr, *gyroConsole_ = nullptr;
    QStringList pendingDeviceLog_;
    QLabel *stateLabel_ = nullptr, *positionLabel_ = nullptr, *timeLabel_ = nullptr, *rateLabel_ = nullptr,
           *droppedLabel_ = nullptr;
    northseek::widgets::TableAngleReadout* angleReadout_ = nullptr; // a rotation's angle source (issue #16)
    QAction *startAct_ = nullptr, *pauseAct_ = nullptr, *resumeAct_ = nullptr, *abortAct_ = nullptr,
            *exportAct_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QLabel* banner_ = nullptr; // a warning that changes the result, above the rate plot
    QString warning_;
    bool noHeadingShown_ = false; // the banner is showNoHeading's (a re-analysis with a heading clears it)
    QString savedNotes_;          // what session.json holds, to tell typed notes from saved ones
    QByteArray defaultState_;
    QMenu* analysisMenu_ = nullptr;
    ManualViewer* manualViewer_ = nullptr;

    std::unique_ptr<northseek::experiment::Experiment> experiment_;
    std::unique_ptr<northseek::experiment::Replay> replay_;
    northseek::live::LiveView* live_ = nullptr; // what the views show, derived from the stream (a child)
    northseek::HeadingEstimate lastEstimate_;   // what the compass shows: the stream's last, or a re-analysis
    QString sessionDir_;
};
