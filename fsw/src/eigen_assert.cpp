#include "acs/eigen.hpp"

namespace acs {
void onEigenAssertFailure() noexcept { __builtin_trap(); }
}  // namespace acs
