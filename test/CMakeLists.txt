# One test executable per layer (and one for its slow tests); see caper_add_tests.
caper_add_tests(math_tests DIRS framework/math DEPS caper_math)
caper_add_tests(framework_tests DIRS framework/core framework/primitives framework/simulator
                DEPS caper_framework caper_example_msd)
caper_add_tests(models_tests DIRS models/multibody models/srb models/contact models/a1 DEPS caper_models)
caper_add_tests(optimization_tests DIRS optimization/nlp optimization/qp optimization/srb_timing
                optimization/full_body optimization/jump_task DEPS caper_optimization)
