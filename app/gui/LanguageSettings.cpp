#include "gui/LanguageSettings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include <cstring>
#include <memory>

namespace zm::gui {

namespace {
const char* kSettingsKey = "ui/language";

// The context tr() asks for at run time is not always the one lupdate filed a message
// under: a Q_OBJECT class asks for its qualified name ("zm::gui::MainWindow") while
// lupdate 6.4 files classes defined in a C++17 nested namespace under the bare name
// ("MainWindow"); the files' own tr() helpers ask for "zm::doc::ProjectFile" while
// lupdate files each call under the scope it sits in ("zm::doc", "zm::doc::Reader",
// "ShapeScene::Impl" ...). So a miss is looked up again under the shorter spellings of
// the context and then under every context of the catalogue, which the build lists in
// zoomorph_contexts.txt beside the .qm files (translations/CMakeLists.txt). An English
// source text is unique enough in this program for the first match to be the right one.
class ContextTolerantTranslator : public QTranslator {
public:
    explicit ContextTolerantTranslator(QList<QByteArray> contexts) : contexts_(std::move(contexts)) {}

    QString translate(const char* context, const char* source, const char* disambiguation, int n) const override {
        QString t = QTranslator::translate(context, source, disambiguation, n);
        if (!t.isEmpty() || !context) return t;
        // "zm::render::ShapeScene" -> "render::ShapeScene" -> "ShapeScene".
        for (const char* c = std::strstr(context, "::"); c && t.isEmpty(); c = std::strstr(c + 2, "::"))
            t = QTranslator::translate(c + 2, source, disambiguation, n);
        for (const QByteArray& c : contexts_) {
            if (!t.isEmpty()) break;
            t = QTranslator::translate(c.constData(), source, disambiguation, n);
        }
        return t;
    }

private:
    QList<QByteArray> contexts_;
};

/// The context names listed in zoomorph_contexts.txt (one per line); empty when absent.
QList<QByteArray> catalogueContexts(const QString& directory) {
    QFile f(QDir(directory).filePath(QStringLiteral("zoomorph_contexts.txt")));
    QList<QByteArray> out;
    if (!f.open(QIODevice::ReadOnly)) return out;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (!line.trimmed().isEmpty()) out.push_back(line.trimmed());
    return out;
}

// The translators installed now (owned here: QCoreApplication only keeps pointers).
std::unique_ptr<QTranslator>& appTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
std::unique_ptr<QTranslator>& qtTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
QString& installedCode() {
    static QString code = QStringLiteral("en");
    return code;
}

QString catalogueFile(const QString& code) {
    return QDir(translationsDirectory()).filePath(QStringLiteral("zoomorph_%1.qm").arg(code));
}

void removeInstalled() {
    for (auto* t : {&appTranslator(), &qtTranslator()})
        if (*t) {
            QCoreApplication::removeTranslator(t->get());
            t->reset();
        }
    installedCode() = QStringLiteral("en");
}
}  // namespace

std::vector<LanguageChoice> availableLanguages() {
    std::vector<LanguageChoice> out;
    out.push_back({QString(), QCoreApplication::translate("zm::gui::LanguageSettings", "System (%1)")
                                  .arg(QLocale::system().nativeLanguageName())});
    out.push_back({QStringLiteral("en"), QStringLiteral("English")});
    // Native names: a user who cannot read the current language still finds their own.
    const std::pair<const char*, const char*> known[] = {{"de", "Deutsch"}, {"zh_CN", "简体中文"}};
    for (const auto& [code, name] : known)
        if (QFileInfo::exists(catalogueFile(QString::fromLatin1(code))))
            out.push_back({QString::fromLatin1(code), QString::fromUtf8(name)});
    return out;
}

QString translationsDirectory() {
    const QString env = qEnvironmentVariable("ZM_TRANSLATIONS_DIR");
    if (!env.isEmpty()) return env;
    // As the plugin folder is found: relative to the executable, the same in the build
    // tree (<build>/bin, <build>/share) and in an installation (<prefix>/bin, <prefix>/share).
    return QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../share/zoomorph/translations"));
}

QString savedLanguage() { return QSettings().value(QLatin1String(kSettingsKey)).toString(); }

void saveLanguage(const QString& code) { QSettings().setValue(QLatin1String(kSettingsKey), code); }

QString systemLanguage() {
    for (QString ui : QLocale::system().uiLanguages()) {
        ui.replace(QLatin1Char('-'), QLatin1Char('_'));
        if (ui.startsWith(QLatin1String("en"))) return QStringLiteral("en");
        // "de_DE" uses zoomorph_de; "zh_CN" / "zh_Hans_CN" / "zh" use zoomorph_zh_CN.
        const QString code = ui.startsWith(QLatin1String("zh")) ? QStringLiteral("zh_CN") : ui.section(QLatin1Char('_'), 0, 0);
        if (QFileInfo::exists(catalogueFile(code))) return code;
    }
    return QStringLiteral("en");
}

bool installLanguage(const QString& requested, QString* error) {
    const QString code = requested.isEmpty() ? systemLanguage() : requested;
    removeInstalled();
    if (code == QLatin1String("en")) return true;
    std::unique_ptr<QTranslator> t = std::make_unique<ContextTolerantTranslator>(catalogueContexts(translationsDirectory()));
    const QString file = catalogueFile(code);
    if (!t->load(file)) {
        if (error)
            *error = QCoreApplication::translate("zm::gui::LanguageSettings", "The translation %1 could not be loaded (%2).")
                         .arg(code, QDir::toNativeSeparators(file));
        return false;
    }
    QCoreApplication::installTranslator(t.get());
    appTranslator() = std::move(t);
    // Qt's own strings (dialog buttons, context menus), when the system has them.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        qtTranslator() = std::move(qt);
    }
    installedCode() = code;
    return true;
}

QString installedLanguage() { return installedCode(); }

QString languageArgument(const QStringList& arguments) {
    for (int i = 1; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        if (a == QLatin1String("--language") && i + 1 < arguments.size()) return arguments[i + 1];
        if (a.startsWith(QLatin1String("--language="))) return a.mid(11);
    }
    return {};
}

QString normalizeLanguage(const QString& text) {
    QString t = text.trimmed().toLower();
    t.replace(QLatin1Char('-'), QLatin1Char('_'));
    if (t == QLatin1String("system")) return QStringLiteral("");
    if (t == QLatin1String("en") || t.startsWith(QLatin1String("en_")) || t == QLatin1String("english")) return QStringLiteral("en");
    if (t == QLatin1String("de") || t.startsWith(QLatin1String("de_")) || t == QLatin1String("deutsch") || t == QLatin1String("german"))
        return QStringLiteral("de");
    if (t == QLatin1String("zh") || t.startsWith(QLatin1String("zh_")) || t == QLatin1String("chinese")) return QStringLiteral("zh_CN");
    return {};
}

}  // namespace zm::gui
