// Linked into a second build of the example plugin (tests/CMakeLists.txt,
// fb_example_plugin_rebuilt): the same controller in other bytes, as a rebuild after a change
// gives, for the gate's test that a baseline tells the two builds apart.
extern "C" __attribute__((visibility("default"))) const char forcebench_test_rebuilt_stamp[] =
    "rebuilt";
