#pragma once

#include "base/Diagnostic.h"
#include "mission/Mission.h"

#include <QString>

namespace fp {

// A problem as the app shows it: what it is about, named as the app names it ("Take-off (tool T)",
// "obstacle \"tree 1\": Radius", "Altitude band min") rather than by its JSON pointer, and the fix in the
// app's own terms (a new mission is told to draw the box, not that "the box is empty or inverted").
struct ProblemText {
    QString place;    // where to look in the app
    QString message;  // what is wrong
    QString fix;      // what to do, in the app
    QString line() const;  // "place: message" and "Fix: ..." on a second line
};

ProblemText problemText(const Diagnostic& d, const Mission& m);

// A message of the planner's (verdict, flight check, export refusal) in the app's terms: where it names a mission
// file's field or a command-line option, the control the app has for it instead ("Site elevation (Mission
// settings)", "the export's Start time"), or the remedy the app offers where it has none.
QString appTerms(const std::string& coreText);

// The objectName of the control the app shows for a mission-file field ("/flight/cruise_speed_mps" ->
// "cruiseSpeed"), by the same table problemText names it from; empty when the app has none (a test fails then).
QString problemControl(const QString& field);
QString appTerms(const QString& coreText);

} // namespace fp
