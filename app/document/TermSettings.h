#pragma once
// The designer's energy-term settings as the project document and file hold them: which
// terms a design uses, each term's weight w_t of Eq. (2), and the parameter values changed
// from a term's declared defaults (sdk/Parameters.h). Plain data (QtCore only), so that the
// project-file library (zm_projectfile) reads and writes them without knowing the plugins;
// what a loaded plugin makes of them is checked by checkTermSettings (TermSettingsCheck.h).
//
// Settings of a term no loaded plugin provides are kept as they are (and saved again), so
// opening a project where a plugin is missing and saving it does not lose them.
#include <QMap>
#include <QString>

namespace zm::doc {

inline constexpr double kDefaultWeight = 1.0;
inline constexpr double kMaxWeight = 10.0;  ///< the weight sliders' range is [0, kMaxWeight]

/// term id → on/off as the designer set it (a missing term: the term's default-on).
using TermsEnabled = QMap<QString, bool>;
/// term id → parameter name → value (Choice: the index into its choices; Boolean: 0 or 1),
/// only the values the designer changed: the others stay the term's declared defaults
/// exactly.
using TermParameterValues = QMap<QString, QMap<QString, double>>;

}  // namespace zm::doc
