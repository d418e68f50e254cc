// LeakSanitizer (ASan builds): Mesa's OSMesa keeps one framebuffer record per
// colour buffer ever made current in a global list that it never frees (the
// renderer destroys its own contexts and buffers). Not ours to fix: suppress
// leaks allocated inside libOSMesa. LSan calls this hook when it is linked in;
// in other builds it is an unused function.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
