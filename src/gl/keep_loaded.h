#pragma once
// LeakSanitizer reports at exit, after eglTerminate or glfwTerminate has
// unloaded the GL driver: the stacks of the driver's own allocations then
// point into unmapped memory, no suppression can name the driver, and every
// GL test fails. So in sanitizer builds every library loaded once a context
// exists stays loaded until exit; elsewhere this does nothing.

namespace dimple::gl {

// Call with a context current (the driver is loaded by then).
void keepLoadedLibrariesForLeakReports();

} // namespace dimple::gl
