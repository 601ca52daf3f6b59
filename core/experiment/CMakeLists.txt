# core/experiment: plans (JSON), the sequencer state machine, the model bench (simulate), the experiment facade
# (bench -> sequencer -> recorder + live estimator) and replay. QtCore only.
add_library(northseek_experiment STATIC
    plan.h plan.cpp event.h sequencer.h sequencer.cpp model_bench.h model_bench.cpp experiment.h experiment.cpp)
target_include_directories(northseek_experiment PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_experiment PUBLIC northseek_recording northseek_io northseek_emulators northseek_northfinding
                                                  northseek_noise northseek_math northseek_core Qt6::Core)
northseek_target_warnings(northseek_experiment)
