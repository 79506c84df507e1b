#include "gui/PreferencesDialog.h"

#include "gui/LanguageSettings.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>

namespace zm::gui {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
    setObjectName(QStringLiteral("preferencesDialog"));
    setWindowTitle(tr("Preferences"));
    auto* v = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    language_ = new QComboBox(this);
    language_->setObjectName(QStringLiteral("languageCombo"));
    language_->setToolTip(tr("Language of menus, docks and messages"));
    for (const LanguageChoice& l : availableLanguages()) language_->addItem(l.name, l.code);
    language_->setCurrentIndex(std::max(0, language_->findData(savedLanguage())));
    form->addRow(tr("&Language:"), language_);
    v->addLayout(form);
    note_ = new QLabel(this);
    note_->setObjectName(QStringLiteral("languageNote"));
    note_->setWordWrap(true);
    v->addWidget(note_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    v->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        apply();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(language_, &QComboBox::currentIndexChanged, this, &PreferencesDialog::updateNote);
    updateNote();
}

void PreferencesDialog::updateNote() {
    const QString code = language_->currentData().toString();
    const QString effective = code.isEmpty() ? systemLanguage() : code;
    note_->setText(effective == installedLanguage()
                       ? QString()
                       : tr("The new language applies when Zoomorph Studio is started again."));
}

bool PreferencesDialog::apply() {
    const QString code = language_->currentData().toString();
    saveLanguage(code);
    return (code.isEmpty() ? systemLanguage() : code) != installedLanguage();
}

}  // namespace zm::gui
