#pragma once
// The user-interface language (issue 9): System (the locale's first UI language the
// project has a catalogue for), English (the source strings) or one of the catalogues
// built into <exe>/../share/zoomorph/translations (zoomorph_de.qm, zoomorph_zh_CN.qm).
// The choice is remembered in QSettings ("ui/language") and installed through a
// QTranslator at start-up, before any window exists; Qt's own catalogue (standard
// dialog buttons) is loaded too when the system has it.
//
// The windows build their texts once, so a change made in Preferences applies at the
// next start (the dialog says so); installLanguage() itself may be called at any time
// and affects everything translated afterwards.
#include <QString>
#include <QStringList>

#include <vector>

namespace zm::gui {

struct LanguageChoice {
    QString code;   ///< "" = system, "en", "de", "zh_CN"
    QString name;   ///< in its own language ("Deutsch"); the system entry is translated
};

/// System, English and every language with a catalogue, in this order.
std::vector<LanguageChoice> availableLanguages();

/// The catalogue folder: $ZM_TRANSLATIONS_DIR when set, else <exe>/../share/zoomorph/translations.
QString translationsDirectory();

/// The saved choice ("" = system) and saving it.
QString savedLanguage();
void saveLanguage(const QString& code);

/// What "" (system) resolves to: the first of the locale's UI languages with a catalogue,
/// else "en".
QString systemLanguage();

/// Installs the catalogue of `code` ("" = system, "en" = none), replacing the one
/// installed before. Returns false and sets `error` when the catalogue is missing or
/// unreadable (the strings then stay English).
bool installLanguage(const QString& code, QString* error = nullptr);
/// The language installed last ("en" when none).
QString installedLanguage();

/// CODE of "--language CODE" / "--language=CODE" in `arguments` (null when absent): read
/// before the command line is parsed, so that --help and errors are translated too.
QString languageArgument(const QStringList& arguments);
/// Maps what a user may type ("de", "DE", "de_DE", "zh", "zh-CN", "system", "english")
/// to a code of availableLanguages(): empty but not null for the system language, a null
/// QString when unknown.
QString normalizeLanguage(const QString& text);

}  // namespace zm::gui
