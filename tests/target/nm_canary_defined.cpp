// Defines what no flight image may contain (heap and stdio functions, operator new/delete,
// RTTI objects): the defined-symbol check must catch every one of them, functions and data
// alike (acs_nm_check_canary_defined), which shows that check can see what it looks for.
// Never linked into an image.
#include <cstddef>

namespace {
unsigned char g_arena[64];
}

extern "C" {
void* malloc(std::size_t) { return g_arena; }
void free(void*) {}
int printf(const char*, ...) { return 0; }
}

void* operator new(std::size_t) { return g_arena; }
void operator delete(void*) noexcept {}

// A polymorphic class whose key function is defined here: its vtable, typeinfo object and
// typeinfo name are defined in this object.
struct RttiCanary {
  virtual ~RttiCanary();
};
RttiCanary::~RttiCanary() = default;
