// Deliberately breaks every flight rule the symbol check looks for: the check must fail
// on this object (a WILL_FAIL test), which shows the check can see what it looks for.
#include <cstdio>
#include <cstdlib>
#include <new>

void* volatile g_acs_nm_canary_sink;

int acs_nm_canary(int n) {
  int* p = new int[static_cast<std::size_t>(n)];
  g_acs_nm_canary_sink = std::malloc(16);  // escapes: the compiler cannot elide the pair
  std::printf("%d\n", p[0]);
  std::free(g_acs_nm_canary_sink);
  delete[] p;
  if (n < 0) {
    std::abort();
  }
  return n;
}
