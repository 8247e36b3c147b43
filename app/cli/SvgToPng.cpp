// Plots are drawn once, as SVG; the PNG is that SVG rendered by Qt's SVG module, offscreen.
#include "Commands.h"

#include "io/AtomicFile.h"

#include <QBuffer>
#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <memory>
#include <thread>

namespace fp::cli {

namespace {

// One chart: rendered into an image and encoded as PNG in memory (no Qt object outlives the call, so it may run
// on any thread), then written atomically like every other output.
bool renderOne(const SvgChart& chart, int widthPx, std::string* error) {
    QSvgRenderer renderer(QByteArray::fromStdString(chart.svg));
    if (!renderer.isValid()) {
        *error = chart.pngPath + ": the SVG could not be parsed";
        return false;
    }
    const QSize size = renderer.defaultSize();
    const int heightPx = size.width() > 0 ? widthPx * size.height() / size.width() : widthPx;
    QImage image(widthPx, heightPx, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter);
    painter.end();
    // Opaque (a white page): written as RGB, not RGBA, at zlib's fast end (quality 70: level 2). A chart of flat
    // colours compresses nearly as well, and a study's two charts were over half of a one-run study's time.
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG", 70)) {
        *error = chart.pngPath + ": the PNG could not be encoded";
        return false;
    }
    return writeFileAtomically(chart.pngPath, png.toStdString(), error);
}

} // namespace

bool svgToPngs(const std::vector<SvgChart>& charts, int widthPx, std::string* error) {
    // Text rendering needs a GUI application; a command-line tool has no display, so use the offscreen platform.
    // It lives only while this function renders: one destroyed after main() returns would crash on exit.
    std::unique_ptr<QGuiApplication> app;
    int argc = 1;
    char name[] = "formation-planner-cli";
    char* argv[] = {name, nullptr};
    if (!QGuiApplication::instance()) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    }
    // The charts are independent, and rendering and encoding are most of a short study's serial tail: one thread
    // a chart (Qt 6 draws text on QImage from any thread; QFontDatabase::supportsThreadedFontRendering is gone).
    std::vector<std::string> errors(charts.size());
    std::vector<char> ok(charts.size(), 0);
    std::vector<std::thread> workers;
    for (size_t i = 1; i < charts.size(); ++i)
        workers.emplace_back([&, i] { ok[i] = renderOne(charts[i], widthPx, &errors[i]); });
    if (!charts.empty()) ok[0] = renderOne(charts[0], widthPx, &errors[0]);
    for (auto& w : workers) w.join();
    std::string all;
    for (size_t i = 0; i < charts.size(); ++i)
        if (!ok[i]) all += (all.empty() ? "" : "; ") + errors[i];
    if (!all.empty() && error) *error = all;
    return all.empty();
}

} // namespace fp::cli
