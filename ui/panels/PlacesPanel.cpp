#include "panels/PlacesPanel.h"

#include "document/MissionDocument.h"

#include "geo/CoordinateText.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include <cmath>

namespace fp {

namespace {
void markInvalid(QLineEdit* e, const QString& why) {
    e->setStyleSheet(why.isEmpty() ? QString() : "QLineEdit { border: 2px solid #d22; }");
    e->setToolTip(why.isEmpty() ? e->property("tip").toString() : why);
}
} // namespace

PlacesPanel::PlacesPanel(MissionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* form = new QFormLayout(this);
    const struct { const char* label; const char* tip; const char* name; } rows[4] = {
        {"Box south-west", "The workspace box's south-west corner: latitude, longitude (or drag it on the map with Select)", "boxSouthWest"},
        {"Box north-east", "The workspace box's north-east corner: latitude, longitude", "boxNorthEast"},
        {"Take-off", "Where the formation's centre takes off: latitude, longitude (or the Take-off tool, T)", "takeoff"},
        {"Landing", "Where the formation's centre lands: latitude, longitude (or the Landing tool, L)", "landing"}};
    for (int i = 0; i < 4; ++i) {
        auto* e = new QLineEdit;
        e->setObjectName(rows[i].name);
        e->setPlaceholderText(tr("latitude, longitude"));
        e->setProperty("tip", tr(rows[i].tip));
        e->setToolTip(tr(rows[i].tip));
        fields_[i] = e;
        form->addRow(tr(rows[i].label), e);
        const Place p = Place(i);
        connect(e, &QLineEdit::editingFinished, this, [this, p] { commit(p); });
    }
    goTo_ = new QLineEdit;
    goTo_->setObjectName("goTo");
    goTo_->setPlaceholderText(tr("latitude, longitude"));
    goTo_->setToolTip(tr("Centre the map on a position (paste one from another map)"));
    auto* go = new QPushButton(tr("Go"));
    go->setToolTip(tr("Centre the map on the position typed (Ctrl+G puts the cursor in the field)"));
    auto* row = new QHBoxLayout;
    row->addWidget(goTo_, 1);
    row->addWidget(go);
    form->addRow(tr("Go to"), row);
    auto goNow = [this] {
        GeoPoint g;
        std::string why;
        if (!parseLatLon(goTo_->text().toStdString(), g, &why)) {
            markInvalid(goTo_, QString::fromStdString(why));
            return;
        }
        markInvalid(goTo_, {});
        emit goToRequested(g);
    };
    connect(goTo_, &QLineEdit::returnPressed, this, goNow);
    connect(go, &QPushButton::clicked, this, goNow);
    connect(doc_, &MissionDocument::changed, this, &PlacesPanel::refresh);
    refresh();
}

QLineEdit* PlacesPanel::field(Place p) const { return fields_[int(p)]; }

void PlacesPanel::refresh() {
    const Mission& m = doc_->mission();
    const GeoPoint places[4] = {m.workspaceSw, m.workspaceNe, m.takeoff, m.landing};
    const bool boxUnset = isUnsetPlace(m.workspaceSw) && isUnsetPlace(m.workspaceNe);
    for (int i = 0; i < 4; ++i) {
        const bool none = i < 2 ? boxUnset : isUnsetPlace(places[i]);
        const QString text = none ? QString() : QString::fromStdString(formatLatLon(places[i]));
        fields_[i]->setText(text);
        fields_[i]->setProperty("shownText", text);
        markInvalid(fields_[i], {});
    }
}

void PlacesPanel::commit(Place p) {
    QLineEdit* e = fields_[int(p)];
    const QString text = e->text().trimmed();
    if (text == e->property("shownText").toString()) return;  // untouched: nothing changes
    GeoPoint g;
    std::string why;
    if (!parseLatLon(text.toStdString(), g, &why)) {
        markInvalid(e, QString::fromStdString(why));
        return;
    }
    markInvalid(e, {});
    Mission m = doc_->mission();
    switch (p) {
    case Place::BoxSouthWest:
    case Place::BoxNorthEast: {
        GeoPoint sw = m.workspaceSw, ne = m.workspaceNe;
        (p == Place::BoxSouthWest ? sw : ne) = g;
        // The first corner typed into a new mission: the other starts 50 m away, so there is a box to see.
        if (isUnsetPlace(p == Place::BoxSouthWest ? ne : sw)) {
            const double dLat = 50.0 / 111320.0, dLon = dLat / std::max(0.01, std::cos(g.latDeg * M_PI / 180.0));
            if (p == Place::BoxSouthWest) ne = {g.latDeg + dLat, g.lonDeg + dLon};
            else sw = {g.latDeg - dLat, g.lonDeg - dLon};
        }
        doc_->setWorkspaceBox(sw, ne);
        break;
    }
    case Place::Takeoff: doc_->setTakeoff(g); break;
    case Place::Landing: doc_->setLanding(g); break;
    }
}

} // namespace fp
