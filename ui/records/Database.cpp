// (in progress)
#include "ui/records/Database.h"
namespace softcpm {
Database::~Database() = default;
}
