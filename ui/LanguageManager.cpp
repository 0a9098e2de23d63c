// (in progress)
#include "ui/LanguageManager.h"
namespace softcpm {
LanguageManager::LanguageManager(QObject* parent) : QObject(parent) {}
LanguageManager::~LanguageManager() = default;
}
