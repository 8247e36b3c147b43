// The main window's file handling: open, save (atomic, with the extension), recent files, autosave and its
// restore, the mission's imagery and DEM, obstacle import, and the plan's export.
#include "window/MainWindow.h"

#include "dialogs/FetchImageryDialog.h"

#include "panels/FormationPanel.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "document/Autosave.h"
#include "document/RecentFiles.h"
#include "document/RasterChoice.h"
#include "panels/ObstacleTableModel.h"
#include "panels/ProblemsPanel.h"
#include "panels/SettingsPanel.h"
#include "charts/ConvergenceChart.h"
#include "planning/PlanController.h"
#include "planning/PlanExport.h"
#include "planning/PlanSession.h"
#include "charts/ProfileView.h"
#include "dialogs/ExportDialog.h"
#include "view3d/ThreeDView.h"
#include "dialogs/ComparisonDialog.h"
#include "panels/TextCellDelegate.h"
#include "text/ProblemText.h"

#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"

#include "mission/MissionJson.h"
#include "interop/ObstacleImport.h"
#include "terrain/DemTerrain.h"

#include "raster/GeoRaster.h"

#include <QActionGroup>
#include <QDialog>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QIcon>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QAbstractSpinBox>
#include <QKeyEvent>

namespace fp {

bool MainWindow::exportPlanTo(const QString& dir, bool overrideUnsafe, const FlightCheckOptions& options) {
    const auto plan = session_->currentPlan();
    if (!plan || !plan->workspace || plan->status == PlanStatus::Invalid) {
        showError(tr("Export"), tr("There is no plan to export."));
        return false;
    }
    return exportPlanTo(dir, overrideUnsafe, scheduleExport(*plan, options));
}

bool MainWindow::exportPlanTo(const QString& dir, bool overrideUnsafe, const ScheduledExport& scheduled) {
    const PlanExportOutcome out = exportPlanFolder(doc_->mission(), scheduled, dir, overrideUnsafe);
    if (!out.ok) {
        showError(tr("Export"), out.error);
        return false;
    }
    // The next export offers the same folder for this mission.
    QSettings s;
    QVariantMap folders = s.value("exportFolders").toMap();
    folders[doc_->filePath()] = dir;
    s.setValue("exportFolders", folders);
    statusBar()->showMessage(out.summary, 8000);
    return true;
}

QString MainWindow::importObstaclesFrom(const QString& path, const QString& crs) {
    // Obstacles that cannot touch the box are refused (their coordinates or CRS are not this mission's); a mission
    // still without a box takes them as they are.
    const Mission& now = doc_->mission();
    std::optional<ImportBox> box;
    if (!isUnsetPlace(now.workspaceSw) || !isUnsetPlace(now.workspaceNe)) box = ImportBox{now.workspaceSw, now.workspaceNe};
    const ObstacleImport r = importObstacles(path.toStdString(), crs.toStdString(), box);
    const QString report = QString::fromStdString(r.diagnostics.toString()).trimmed();
    if (!r.ok) {
        showError(tr("Cannot import %1").arg(QFileInfo(path).fileName()), report);
        return report;
    }
    Mission m = doc_->mission();
    m.obstacles.insert(m.obstacles.end(), r.obstacles.begin(), r.obstacles.end());
    if (!r.obstacles.empty()) doc_->apply(m, tr("Import %1 obstacles").arg(r.obstacles.size()));
    const QString summary = tr("Imported %1 obstacles from %2.").arg(r.obstacles.size()).arg(QFileInfo(path).fileName());
    if (!report.isEmpty()) {
        // Rows that were left out are shown, never dropped silently.
        lastError_ = report;
        if (!quiet_) QMessageBox::information(this, tr("Import"), summary + "\n\n" + tr("Left out:") + "\n" + report);
    } else {
        statusBar()->showMessage(summary, 8000);
    }
    return summary + (report.isEmpty() ? QString() : "\n" + report);
}

bool MainWindow::openFile(const QString& path) {
    QString error;
    if (!doc_->load(path, &error)) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecent(QFileInfo(path).absoluteFilePath());
    session_->showSavedPlan();
    return true;
}

bool MainWindow::saveTo(const QString& path) {
    QString error;
    if (!doc_->save(path, &error)) {
        showError(tr("Cannot save"), error);
        return false;
    }
    autosave_->discard();
    addRecent(QFileInfo(path).absoluteFilePath());
    return true;
}

void MainWindow::addRecent(const QString& path) { recent_->add(path); }

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& p : recent_->files()) {
        QAction* a = recentMenu_->addAction(QFileInfo(p).fileName());
        a->setToolTip(p);
        connect(a, &QAction::triggered, this, [this, p] { if (maybeSave()) openFile(p); });
    }
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified() || quiet_) return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"), tr("The mission has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) {
        if (doc_->filePath().isEmpty() || doc_->mission().fromScene) {
            const QString p = askSavePath(tr("Save mission"));
            return !p.isEmpty() && saveAs(p);
        }
        return saveTo(doc_->filePath());
    }
    return true;
}

QString MainWindow::autosavePath() { return Autosave::path(); }

void MainWindow::autosaveNow() {
    QString error;
    if (!autosave_->saveNow(&error)) statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 10000);
}

void MainWindow::offerAutosave() {
    if (!autosave_->exists()) return;
    const auto answer = QMessageBox::question(this, tr("Recover unsaved work"), recoveryQuestion());
    if (answer == QMessageBox::Yes) restoreAutosave();
    else autosave_->discard();
}

QString MainWindow::recoveryQuestion() const { return autosave_->recoveryQuestion(); }

bool MainWindow::restoreAutosave() {
    QString error;
    if (autosave_->restore(&error)) return true;
    showError(tr("Cannot restore"), error);
    return false;
}

bool MainWindow::setDemFile(const QString& path) {
    const std::string dem = path.endsWith(".zip", Qt::CaseInsensitive)
                                ? ("/vsizip/" + path + "/" + QFileInfo(path).completeBaseName()).toStdString()
                                : path.toStdString();
    const RasterChoice choice = chooseNameableRaster(QString::fromStdString(dem), path, quiet_ ? nullptr : this);
    if (choice.gdalPath.isEmpty()) {
        if (!choice.error.isEmpty()) showError(tr("Not a DEM"), choice.error);
        return false;
    }
    const std::string named = choice.gdalPath.toStdString();
    Diagnostics d;
    if (!checkDemFile(named, d)) {
        showError(tr("Not a DEM"), QString::fromStdString(d.toString()).trimmed());
        return false;
    }
    Mission m = doc_->mission();
    m.terrain.kind = TerrainSpec::Kind::Dem;
    m.terrain.demFile = named;
    // An SRTM tile's heights are above the EGM96 geoid (as a mission file reads one); another file states no datum
    // here (the site elevation in Mission settings gives sea level), whatever the last terrain stated.
    const bool srtm = path.contains(".hgt", Qt::CaseInsensitive);
    m.terrain.verticalDatum = srtm ? "egm96" : "amsl";
    m.terrain.datumStated = srtm;
    m.terrain.datumAmslM = 0.0;
    if (srtm) m.siteElevationAmslM.reset();  // the tile states it: the two may not both be given
    doc_->apply(m, tr("DEM terrain"));
    announceCopy(choice, path);
    return true;
}

void MainWindow::chooseDem() {
    const QString p = QFileDialog::getOpenFileName(this, tr("Set DEM"), fileDialogFolder(),
                                                   tr("Height rasters (*.tif *.tiff *.hgt *.zip *.img *.asc);;All files (*)"));
    if (!p.isEmpty()) setDemFile(p);
}

namespace {
// The box: the largest latitude/longitude rectangle inside the image (a projected image's edges are not quite
// parallels and meridians), so there is imagery under all of it.
void setBoxToImageExtent(const GeoRaster& raster, Mission& m) {
    const auto c = raster.cornersGeo();  // upper left, upper right, lower right, lower left
    m.workspaceSw = {std::max(c[2].latDeg, c[3].latDeg), std::max(c[0].lonDeg, c[3].lonDeg)};
    m.workspaceNe = {std::min(c[0].latDeg, c[1].latDeg), std::min(c[1].lonDeg, c[2].lonDeg)};
}
} // namespace

bool MainWindow::newMissionFromImage(const QString& path) {
    const RasterChoice choice = chooseNameableRaster(path, path, quiet_ ? nullptr : this);
    if (choice.gdalPath.isEmpty()) {
        if (!choice.error.isEmpty()) showError(tr("Cannot use %1").arg(QFileInfo(path).fileName()), choice.error);
        return false;
    }
    Mission m = blankMission();
    m.name = QFileInfo(path).completeBaseName().toStdString();
    m.imageryFile = QFileInfo(choice.gdalPath).absoluteFilePath().toStdString();
    setBoxToImageExtent(*choice.picked, m);
    doc_->newMission();
    doc_->apply(m, tr("New mission from %1").arg(QFileInfo(path).fileName()));
    map_->fitMission();
    announceCopy(choice, path);
    return true;
}

bool MainWindow::setImageryFile(const QString& path) {
    const RasterChoice choice = chooseNameableRaster(path, path, quiet_ ? nullptr : this);
    if (choice.gdalPath.isEmpty()) {
        if (!choice.error.isEmpty()) showError(tr("Cannot use %1").arg(QFileInfo(path).fileName()), choice.error);
        return false;
    }
    Mission m = doc_->mission();
    m.imageryFile = QFileInfo(choice.gdalPath).absoluteFilePath().toStdString();
    doc_->apply(m, tr("Set imagery"));
    announceCopy(choice, path);
    return true;
}

void MainWindow::announceCopy(const RasterChoice& choice, const QString& chosen) {
    if (!choice.warning.isEmpty()) {
        lastNotice_ = choice.warning;
        if (!quiet_) QMessageBox::information(this, tr("Not named by the mission"), choice.warning);
    } else if (!choice.copyPath.isEmpty()) {
        lastNotice_ = tr("%1 is in a format a mission cannot name: the mission names its GeoTIFF copy, %2.")
                          .arg(QFileInfo(chosen).fileName(), QDir::toNativeSeparators(choice.copyPath));
    } else {
        return;
    }
    statusBar()->showMessage(lastNotice_, 15000);
}

FetchImageryDialog* MainWindow::openFetchImageryDialog() {
    auto* dialog = new FetchImageryDialog(doc_->mission(), fileDialogFolder(), [this](const QString& path) {
        // A mission with no box yet takes the fetched area's, in the same undo step: that area is what the
        // operator just drew the corners of.
        if (isUnsetPlace(doc_->mission().workspaceSw) && isUnsetPlace(doc_->mission().workspaceNe)) {
            Diagnostics d;
            const auto raster = GeoRaster::open(path.toStdString(), d);
            if (!raster) {
                showError(tr("Cannot use %1").arg(QFileInfo(path).fileName()), QString::fromStdString(d.toString()).trimmed());
                return false;
            }
            Mission m = doc_->mission();
            m.imageryFile = QFileInfo(path).absoluteFilePath().toStdString();
            setBoxToImageExtent(*raster, m);
            doc_->apply(m, tr("Fetch imagery and set the box"));
            map_->fitMission();
            statusBar()->showMessage(tr("Imagery fetched: %1; the workspace box is its extent").arg(QFileInfo(path).fileName()), 15000);
            return true;
        }
        if (!setImageryFile(path)) return false;
        statusBar()->showMessage(tr("Imagery fetched: %1").arg(QFileInfo(path).fileName()), 15000);
        return true;
    }, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->show();
    return dialog;
}

QString MainWindow::userGuidePath() {
    // Beside the build (build/app/ in a checkout), else where the sources were.
    const QString app = QCoreApplication::applicationDirPath();
    for (const QString& p : {app + "/../../docs/user-guide.md", app + "/../docs/user-guide.md", app + "/../share/formation-planner/docs/user-guide.md"})
        if (QFileInfo::exists(p)) return QFileInfo(p).canonicalFilePath();
    return QStringLiteral(FP_DOCS_DIR "/user-guide.md");
}

void MainWindow::showUserGuide() {
    auto* dialog = new QDialog(this);
    dialog->setObjectName("UserGuide");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Formation Planner: user guide"));
    auto* text = new QTextBrowser;
    text->setObjectName("UserGuideText");
    text->setOpenExternalLinks(true);
    const QString path = userGuidePath();
    text->setSearchPaths({QFileInfo(path).absolutePath()});
    if (QFileInfo::exists(path)) text->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    else text->setPlainText(tr("The user guide (docs/user-guide.md) is not installed beside this program: %1").arg(path));
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(text);
    dialog->resize(900, 700);
    dialog->show();
}

bool MainWindow::saveAs(const QString& typed) {
    // The Open dialog lists *.json: a name typed without it would be hidden there.
    QString path = typed;
    if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".mission.json";
    return saveTo(path);
}

QString MainWindow::askSavePath(const QString& title) {
    const QString start = doc_->filePath().isEmpty() ? fileDialogFolder() : doc_->filePath();
    return QFileDialog::getSaveFileName(this, title, start, tr("Missions (*.json)"));
}

QString MainWindow::fileDialogFolder() const {
    if (!doc_->filePath().isEmpty()) return QFileInfo(doc_->filePath()).absolutePath();
    const QString last = recent_->lastFolder();
    return !last.isEmpty() && QFileInfo(last).isDir() ? last : QDir::homePath();
}

QString MainWindow::exportFolder() const {
    const QString last = QSettings().value("exportFolders").toMap().value(doc_->filePath()).toString();
    if (!last.isEmpty()) return last;
    return (doc_->filePath().isEmpty() ? fileDialogFolder() : QFileInfo(doc_->filePath()).absolutePath()) + "/plan-output";
}

} // namespace fp
