// A shared library that is not a robot plugin: none of the three functions.
extern "C" __attribute__((visibility("default"))) int evermap_fixture_unrelated() { return 3; }
