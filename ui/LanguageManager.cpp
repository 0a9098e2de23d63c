#include "ui/LanguageManager.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>

namespace softcpm {

namespace {

constexpr auto kSettingsKey = "ui/language";

/// The compiled-in translation of @p code (qt_add_translations, prefix /i18n).
QString appTranslationPath(const QString& code) {
    return QStringLiteral(":/i18n/softcpm_%1.qm").arg(code);
}

}  // namespace

LanguageManager::LanguageManager(QObject* parent) : QObject(parent) {}

LanguageManager::~LanguageManager() {
    // Translators must leave the application before they are destroyed.
    if (m_translator) QCoreApplication::removeTranslator(m_translator.get());
    if (m_qtTranslator) QCoreApplication::removeTranslator(m_qtTranslator.get());
}

QStringList LanguageManager::languages() {
    return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("zh_TW")};
}

QString LanguageManager::nativeName(const QString& code) {
    if (code == QLatin1String("en")) return QStringLiteral("English");
    if (code == QLatin1String("de")) return QStringLiteral("Deutsch");
    if (code == QLatin1String("zh_TW")) return QString::fromUtf8("繁體中文");
    return code;
}

bool LanguageManager::setLanguage(const QString& code) {
    if (!languages().contains(code)) return false;

    auto translator = std::make_unique<QTranslator>();
    const bool loaded = translator->load(appTranslationPath(code));
    // English is the source language: without its (identity) translation the sources show.
    if (!loaded && code != QLatin1String("en")) return false;

    // Qt's own strings (standard buttons, file dialogs), when the system has them.
    std::unique_ptr<QTranslator> qtTranslator;
    if (code != QLatin1String("en")) {
        qtTranslator = std::make_unique<QTranslator>();
        if (!qtTranslator->load(QStringLiteral("qtbase_") + code,
                                QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            qtTranslator.reset();
        }
    }

    if (m_translator) QCoreApplication::removeTranslator(m_translator.get());
    if (m_qtTranslator) QCoreApplication::removeTranslator(m_qtTranslator.get());
    m_translator.reset();
    m_qtTranslator = std::move(qtTranslator);
    if (loaded) m_translator = std::move(translator);
    // installTranslator() and removeTranslator() post LanguageChange to every widget.
    if (m_qtTranslator) QCoreApplication::installTranslator(m_qtTranslator.get());
    if (m_translator) QCoreApplication::installTranslator(m_translator.get());
    m_language = code;
    QSettings().setValue(QLatin1String(kSettingsKey), code);
    return true;
}

QString LanguageManager::savedLanguage() const {
    const QString saved = QSettings().value(QLatin1String(kSettingsKey)).toString();
    if (languages().contains(saved)) return saved;
    const QLocale system = QLocale::system();
    if (system.language() == QLocale::German) return QStringLiteral("de");
    if (system.language() == QLocale::Chinese &&
        (system.script() == QLocale::TraditionalChineseScript ||
         system.territory() == QLocale::Taiwan)) {
        return QStringLiteral("zh_TW");
    }
    return QStringLiteral("en");
}

}  // namespace softcpm
