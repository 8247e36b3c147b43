// Plots are drawn once, as SVG; the PNG is that SVG rendered by Qt's SVG module, offscreen.
#include "Commands.h"

#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <memory>

namespace fp::cli {

bool svgToPng(const std::string& svg, const std::string& pngPath, int widthPx, std::string* error) {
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
    QSvgRenderer renderer(QByteArray::fromStdString(svg));
    if (!renderer.isValid()) {
        *error = "the SVG could not be parsed";
        return false;
    }
    const QSize size = renderer.defaultSize();
    const int heightPx = size.width() > 0 ? widthPx * size.height() / size.width() : widthPx;
    QImage image(widthPx, heightPx, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter);
    painter.end();
    // Opaque (a white page): written as RGB, not RGBA, at zlib's fast end (quality 70: level 2). A chart of flat
    // colours compresses nearly as well, and a study's two charts were over half of a one-run study's time.
    if (!image.convertToFormat(QImage::Format_RGB32).save(QString::fromStdString(pngPath), "PNG", 70)) {
        *error = pngPath + ": cannot be written";
        return false;
    }
    return true;
}

} // namespace fp::cli
