// A shared library that is not a clutterplan plugin: it exports no entry symbol.
extern "C" __attribute__((visibility("default"))) int clutterplan_not_the_entry() { return 42; }
