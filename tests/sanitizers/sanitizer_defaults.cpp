// Built into every executable of a TRIBBLES_SANITIZE build, so the defaults
// hold however it is started (ctest, by hand, a script).
//
// Mesa's OSMesa and GLX drivers keep a few hundred bytes of context state
// alive until exit on purpose (one-time allocations, not growth); LeakSanitizer
// would fail every rendering test for them. Leaks in the project's own code
// are still reported.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\n"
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
