#include "document/RasterChoice.h"

#include "raster/GeoRaster.h"
#include "raster/GeoTiffCopy.h"

#include <QApplication>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>

#include <memory>

#include <gdal_priv.h>

namespace fp {

RasterChoice chooseNameableRaster(const QString& gdalPath, const QString& chosenFile, QWidget* parent) {
    RasterChoice choice;
    Diagnostics d;
    trustChosenRaster(gdalPath.toStdString());  // the operator's own choice: every GDAL format (RasterOrigin)
    const std::shared_ptr<const GeoRaster> raster = GeoRaster::open(gdalPath.toStdString(), d);
    if (!raster) {
        choice.error = QString::fromStdString(d.toString()).trimmed();
        return choice;
    }
    choice.picked = raster;
    if (missionCanName(*raster)) {
        choice.gdalPath = gdalPath;
        return choice;
    }
    const QString format = QString::fromUtf8(raster->dataset()->GetDriver()->GetMetadataItem(GDAL_DMD_LONGNAME));
    const bool remote = rasterIsRemote(*raster);
    if (remote || geoTiffCopyBytes(*raster) > kMaxGeoTiffCopyBytes) {
        choice.gdalPath = gdalPath;
        choice.warning =
            QObject::tr("%1 is a %2 %3, so the app uses it as it is in this session, but the mission cannot name it: "
                        "opened again (or planned from the command line) it refuses the file. Cut your area out as a "
                        "GeoTIFF (gdal_translate -projwin_srs EPSG:4326 -projwin WEST NORTH EAST SOUTH %1 area.tif) and "
                        "open that.")
                .arg(QFileInfo(chosenFile).fileName(), format,
                     remote ? QObject::tr("description of a tile server (a copy would download all of it)")
                            : QObject::tr("file larger than the app copies (4 GB)"));
        return choice;
    }
    QString target = QString::fromStdString(geoTiffCopyPath(chosenFile.toStdString()));
    if (parent) {
        QApplication::restoreOverrideCursor();
        const auto answer = QMessageBox::question(
            parent, QObject::tr("Save a GeoTIFF copy"),
            QObject::tr("%1 is a %2 file. A mission names only GeoTIFF, PNG, JPEG, WebP, SRTM .hgt or MBTiles rasters, so "
                        "that it opens again on any machine and a mission from someone else cannot make GDAL read "
                        "other files.\n\nSave a GeoTIFF copy and use that?")
                .arg(QFileInfo(chosenFile).fileName(), format),
            QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Save);
        if (answer != QMessageBox::Save) return choice;
        target = QFileDialog::getSaveFileName(parent, QObject::tr("GeoTIFF copy"), target, QObject::tr("GeoTIFF (*.tif)"));
        if (target.isEmpty()) return choice;
    }
    if (!QFileInfo(target).suffix().startsWith("tif", Qt::CaseInsensitive)) target += ".tif";
    std::function<bool(double)> progress;
    std::unique_ptr<QProgressDialog> dialog;
    if (parent) {
        dialog = std::make_unique<QProgressDialog>(QObject::tr("Writing %1...").arg(QFileInfo(target).fileName()),
                                                   QObject::tr("Cancel"), 0, 1000, parent);
        dialog->setWindowModality(Qt::WindowModal);
        dialog->setMinimumDuration(500);
        progress = [&dialog](double fraction) {
            dialog->setValue(int(fraction * 1000));
            QCoreApplication::processEvents();
            return !dialog->wasCanceled();
        };
    }
    const bool written = writeGeoTiffCopy(*raster, target.toStdString(), d, progress);
    if (dialog && dialog->wasCanceled()) return choice;
    if (!written) {
        choice.error = QString::fromStdString(d.toString()).trimmed();
        return choice;
    }
    choice.gdalPath = QFileInfo(target).absoluteFilePath();
    choice.copyPath = choice.gdalPath;
    return choice;
}

} // namespace fp
