// (in progress)
#include "ui/AppContext.h"
#include "ui/SessionHost.h"
namespace softcpm {
AppContext::~AppContext() = default;
}
