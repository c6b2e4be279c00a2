// Deliberately breaks every flight rule the symbol checks look for: the host check
// (fsw_symbols_canary) and the target one (acs_nm_check_canary) must catch each reference,
// which shows the checks can see what they look for.
#include <cstdio>
#include <cstdlib>
#include <new>

void* volatile g_acs_nm_canary_sink;

int acs_nm_canary(int n) {
  int* p = new int[static_cast<std::size_t>(n)];
  g_acs_nm_canary_sink = std::malloc(16);  // escapes: the compiler cannot elide the pair
  if (g_acs_nm_canary_sink == nullptr) {
    std::abort();
  }
  std::printf("%d\n", p[0]);
  std::free(g_acs_nm_canary_sink);
  delete[] p;
  return n;
}
