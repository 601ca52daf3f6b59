#include "widgets/report/report_plots.h"

#include <QBuffer>
#include <QFile>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace northseek::report {

std::vector<ReportPlot> buildPlots(const ReportModel& model) {
    Q_UNUSED(model);
    return {};
}

void paintPlot(const ReportPlot& plot, QPainter* painter, const QRectF& rect) {
    painter->save();
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(9.5);
    f.setBold(true);
    painter->setFont(f);
    const double titleH = 20.0;
    painter->drawText(QRectF(rect.left(), rect.top(), rect.width(), titleH), Qt::AlignLeft | Qt::AlignVCenter,
                      plot.title);
    if (plot.paint)
        plot.paint(painter, QRectF(rect.left(), rect.top() + titleH, rect.width(), rect.height() - titleH));
    painter->restore();
}

QByteArray plotSvg(const ReportPlot& plot, int width) {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    const int height = int(width * plot.aspect);
    QSvgGenerator gen;
    gen.setOutputDevice(&buffer);
    gen.setSize(QSize(width, height));
    gen.setViewBox(QRect(0, 0, width, height));
    gen.setTitle(plot.title);
    gen.setDescription(plot.caption);
    QPainter p(&gen);
    paintPlot(plot, &p, QRectF(0, 0, width, height));
    p.end();
    return buffer.data();
}

bool exportPlot(const ReportPlot& plot, const QString& path, PlotFormat format, QString* error) {
    QByteArray bytes;
    const int width = 800;
    const int height = int(width * plot.aspect);
    if (format == PlotFormat::Svg) {
        bytes = plotSvg(plot, width);
    } else if (format == PlotFormat::Png) {
        QImage img(width * 2, height * 2, QImage::Format_ARGB32_Premultiplied);
        img.fill(Qt::white);
        QPainter p(&img);
        p.setRenderHint(QPainter::Antialiasing);
        p.scale(2.0, 2.0);
        paintPlot(plot, &p, QRectF(0, 0, width, height));
        p.end();
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        img.save(&buffer, "PNG");
    } else {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter writer(&buffer);
        writer.setResolution(96);
        writer.setPageSize(QPageSize(QSizeF(width * 72.0 / 96.0, height * 72.0 / 96.0), QPageSize::Point));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter p(&writer);
        paintPlot(plot, &p, QRectF(0, 0, width, height));
        p.end();
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace northseek::report
