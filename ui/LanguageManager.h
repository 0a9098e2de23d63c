#pragma once
/// @file LanguageManager.h
/// The user interface language: English, German or Traditional Chinese (zh_TW), switchable
/// at run time and remembered in QSettings ("ui/language"). Translations are compiled into the
/// program (qt_add_translations, resource prefix /i18n). Widgets react to
/// QEvent::LanguageChange in changeEvent() by calling their retranslateUi().
///
/// GUI thread only.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTranslator>
#include <memory>

namespace softcpm {

class LanguageManager final : public QObject {
    Q_OBJECT

public:
    explicit LanguageManager(QObject* parent = nullptr);
    ~LanguageManager() override;

    /// "en", "de", "zh_TW".
    static QStringList languages();
    /// The language's own name: "English", "Deutsch", "繁體中文".
    static QString nativeName(const QString& code);

    /// Installs @p code's translator (removing the previous one), remembers it, and lets Qt send
    /// LanguageChange to every widget. False for an unknown code or a missing translation.
    bool setLanguage(const QString& code);
    /// The remembered language, or the system's when it is one of languages(), else "en".
    QString savedLanguage() const;
    QString language() const { return m_language; }

private:
    std::unique_ptr<QTranslator> m_translator;
    std::unique_ptr<QTranslator> m_qtTranslator;
    QString m_language = QStringLiteral("en");
};

}  // namespace softcpm
