// writeReport(): open every output, read the session once, draw the plots once, then write each output from
// the same model and plots.
#include "widgets/report/report.h"

#include "widgets/report/report_internal.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <memory>

namespace northseek::report {

QString pageSizeName(PageSize size) {
    return size == PageSize::Letter ? QStringLiteral("letter") : QStringLiteral("a4");
}

bool parsePageSize(const QString& name, PageSize* size) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("a4"))
        *size = PageSize::A4;
    else if (n == QLatin1String("letter"))
        *size = PageSize::Letter;
    else
        return false;
    return true;
}

QString plotFormatName(PlotFormat format) {
    switch (format) {
    case PlotFormat::Png:
        return QStringLiteral("png");
    case PlotFormat::Pdf:
        return QStringLiteral("pdf");
    case PlotFormat::Svg:
        break;
    }
    return QStringLiteral("svg");
}

bool parsePlotFormat(const QString& name, PlotFormat* format) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("png"))
        *format = PlotFormat::Png;
    else if (n == QLatin1String("svg"))
        *format = PlotFormat::Svg;
    else if (n == QLatin1String("pdf"))
        *format = PlotFormat::Pdf;
    else
        return false;
    return true;
}

namespace {

// Every output is opened first (so a bad path fails before any work) and committed at the end (atomic).
class OutputFile {
public:
    explicit OutputFile(const QString& path) : path_(path) {}
    bool wanted() const { return !path_.isEmpty(); }
    bool isOpen() const { return file_ != nullptr; }
    bool open(QString* error);
    bool commit(const QByteArray& bytes, QString* error);

private:
    QString path_;
    std::unique_ptr<QSaveFile> file_;
};

bool OutputFile::open(QString* error) {
    const QFileInfo info(path_);
    if (info.exists() && info.isDir()) {
        *error = QStringLiteral("cannot write %1: it is a folder").arg(path_);
        return false;
    }
    if (!info.absoluteDir().exists()) {
        *error = QStringLiteral("cannot write %1: folder %2 does not exist").arg(path_, info.absolutePath());
        return false;
    }
    auto file = std::make_unique<QSaveFile>(path_);
    if (!file->open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("cannot write %1: %2").arg(path_, file->errorString());
        return false;
    }
    file_ = std::move(file);
    return true;
}

bool OutputFile::commit(const QByteArray& bytes, QString* error) {
    if (file_->write(bytes) != bytes.size() || !file_->commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(path_, file_->errorString());
        return false;
    }
    return true;
}

struct Outputs {
    OutputFile pdf, html, csv, json;
};

bool openOutputs(const ReportOptions& options, Outputs* outs, QString* error) {
    bool any = !options.plotsDir.isEmpty();
    for (OutputFile* o : {&outs->pdf, &outs->html, &outs->csv, &outs->json}) {
        if (!o->wanted())
            continue;
        any = true;
        if (!o->open(error))
            return false;
    }
    if (!any) {
        *error = QStringLiteral("nothing to write (give a PDF, HTML, CSV, JSON or plots output)");
        return false;
    }
    if (!options.plotsDir.isEmpty() && !QDir().mkpath(options.plotsDir)) {
        *error = QStringLiteral("cannot create the plots folder %1").arg(options.plotsDir);
        return false;
    }
    return true;
}

bool writeOutputs(const ReportModel& model, const std::vector<ReportPlot>& plots,
                  const ReportOptions& options, const Progress& progress, Outputs* outs, QString* error) {
    if (outs->pdf.isOpen()) {
        progress(0.65, QStringLiteral("writing the PDF"));
        QByteArray pdf;
        if (!renderPdf(model, plots, options.pageSize, &pdf, error) || !outs->pdf.commit(pdf, error))
            return false;
    }
    if (outs->html.isOpen()) {
        progress(0.8, QStringLiteral("writing the HTML"));
        if (!outs->html.commit(buildHtml(model, plots, Target::Web).toUtf8(), error))
            return false;
    }
    if (outs->csv.isOpen() && !outs->csv.commit(buildCsv(model), error))
        return false;
    if (outs->json.isOpen() && !outs->json.commit(buildJson(model), error))
        return false;
    if (!options.plotsDir.isEmpty()) {
        progress(0.9, QStringLiteral("exporting plots"));
        if (!exportPlots(plots, options.plotsDir, options.plotFormat, error))
            return false;
    }
    return true;
}

} // namespace

bool writeReport(const QString& sessionDir, const ReportOptions& options, QString* error) {
    QString scratch;
    QString* err = error ? error : &scratch;
    const Progress progress = [&options](double f, const QString& what) {
        if (options.progress)
            options.progress(f, what);
    };
    Outputs outs{OutputFile(options.pdfPath), OutputFile(options.htmlPath), OutputFile(options.csvPath),
                 OutputFile(options.jsonPath)};
    if (!openOutputs(options, &outs, err))
        return false;

    ReportModel model;
    if (!loadReportModel(sessionDir, &model, err, [&](double f, const QString& w) { progress(0.6 * f, w); }))
        return false;
    if (!options.title.isEmpty())
        model.title = options.title;
    progress(0.6, QStringLiteral("drawing plots"));
    const std::vector<ReportPlot> plots = buildPlots(model);
    if (!writeOutputs(model, plots, options, progress, &outs, err))
        return false;
    progress(1.0, QStringLiteral("done"));
    return true;
}

} // namespace northseek::report
