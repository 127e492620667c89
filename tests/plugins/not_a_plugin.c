/* A shared library that exports none of the plug-in functions, not even dualeye_plugin_abi_version: dualeye must
 * refuse it as a controller and as a driver, naming the first symbol it looked for. */
int not_a_dualeye_plugin(void) { return 0; }
