// Built into every executable of a TRIBBLES_SANITIZE build, so the defaults
// hold however it is started (ctest, by hand, a script).
//
// Mesa's OSMesa and GLX drivers keep a few hundred bytes of context state
// alive until exit on purpose (one-time allocations, not growth); LeakSanitizer
// would fail every rendering test for them. Leaks in the project's own code
// are still reported.
//
// The GLX path loads Mesa's DRI driver (swrast_dri.so) with dlopen and
// unloads it when the display closes, before LeakSanitizer looks at the heap
// at exit; its one-time allocations then carry return addresses into unmapped
// memory, which no suppression can name (they showed up as two 56-byte
// "leaks" in a module mis-named libasan.so or tribbles, failing every window
// test). The dlclose below keeps every library mapped until the process ends
// (only in sanitized builds), so the report names the driver and the
// suppression applies.
#include <dlfcn.h>

extern "C" int dlclose(void*) { return 0; }

extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\n"
           "leak:_dri.so\n"
           "leak:libGLX_mesa.so\n"
           "leak:libgallium\n"
           "leak:libLLVM\n"
           "leak:libX11.so\n"
           "leak:libglfw.so\n"
           "leak:libopenal.so\n";
}

// Stop at the first error of any kind, and keep the report readable.
extern "C" const char* __asan_default_options() { return "detect_leaks=1:abort_on_error=0:print_suppressions=0"; }
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
