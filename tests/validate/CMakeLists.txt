# validate() at the library boundary (sim/include/tres/sim/validate.hpp): Parameters and
# AircraftMotion built in code are checked by the scenario file's rules, and simulate() refuses
# them as an InputError naming each field.
tres_test_dir(validate LIBS tres::sim tres::common)
