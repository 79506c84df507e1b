#pragma once
// Edit ▸ Preferences…: the user-interface language (LanguageSettings.h). The choice is
// saved at once; the windows show it from the next start, which the dialog says.
#include <QDialog>

class QComboBox;
class QLabel;

namespace zm::gui {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

    QComboBox* languageBox() const { return language_; }
    /// Saves the choice; true when it differs from the language running now.
    bool apply();

private:
    void updateNote();

    QComboBox* language_;
    QLabel* note_;
};

}  // namespace zm::gui
