#pragma once
// The sections of the report's body, each appended to `h` as HTML. The web page and the PDF are built from
// the same calls, so both say the same thing. Internal to widgets/report.
namespace northseek::report {

class Html;
struct ReportModel;

// The headline heading, or why there is none; for a static run the noise terms instead.
void resultBlock(const ReportModel& m, Html& h);
void methodsTable(const ReportModel& m, Html& h); // every method on the same data
// Latitude, devices, sensor, plan, times and the software versions that recorded and reported.
void setupTable(const ReportModel& m, Html& h);
// Checks of the headline result: amplitude vs Earth rate, implied latitude, error vs a simulated truth, bias.
void diagnostics(const ReportModel& m, Html& h);
void positionsTable(const ReportModel& m, Html& h); // the headline method's per-position means
void allanTable(const ReportModel& m, Html& h);     // the IEEE Std 952 noise terms of the Allan fit
void eventsSection(const ReportModel& m, Html& h);  // faults and recoveries from events.csv

} // namespace northseek::report
