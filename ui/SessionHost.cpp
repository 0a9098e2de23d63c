// (in progress)
#include "ui/SessionHost.h"
namespace softcpm {
SessionHost::~SessionHost() = default;
}
