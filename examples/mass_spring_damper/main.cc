// The framework's smallest demo: the mass-spring-damper under a 1 kHz / 10 kHz PD
// cascade, simulated for 2 s; writes the plant's state as CSV and the diagram as GraphViz dot.

#include <filesystem>
#include <fstream>
#include <iostream>

#include "framework/primitives/vector_log_sink.h"
#include "framework/simulator/simulator.h"
#include "mass_spring_damper_diagram.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::path("out/mass_spring_damper");
  try {
    fs::create_directories(out);
    const caper::examples::MassSpringDamperSetup setup;
    auto diagram = caper::examples::BuildMassSpringDamperDiagram(setup);
    caper::Simulator simulator(*diagram);
    simulator.AdvanceTo(2.0);

    const auto& sink = static_cast<const caper::VectorLogSink&>(diagram->GetSubsystemByName("log"));
    const caper::VectorLog& log =
        sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context()));
    log.WriteCsv((out / "state.csv").string(), {"x", "xdot"});
    std::ofstream((out / "diagram.dot").string()) << diagram->GetGraphvizString();

    const auto& stats = simulator.statistics();
    const auto& integrator = simulator.get_integrator().statistics();
    std::cout << "mass-spring-damper: x(2 s) = " << log.value(log.num_samples() - 1)[0]
              << " m (setpoint " << setup.setpoint << " m)\n"
              << "  " << stats.discrete_updates << " discrete updates, " << integrator.steps
              << " integrator steps, " << integrator.derivative_evaluations
              << " derivative evaluations (" << simulator.get_integrator().name() << ")\n"
              << "output: " << (out / "state.csv").string() << ", "
              << (out / "diagram.dot").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mass_spring_damper: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
