# One benchmark program per layer, written to build/bin.
foreach(bench framework models optimization systems)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_${bench}.cc)
    add_executable(bench_${bench} bench_${bench}.cc)
    target_link_libraries(bench_${bench} PRIVATE caper_${bench} benchmark::benchmark)
    caper_set_warnings(bench_${bench})
  endif()
endforeach()

# SRB contact-timing optimization: a plain timing program over the shipped tasks.
add_executable(bench_srb_timing bench_srb_timing.cc)
target_link_libraries(bench_srb_timing PRIVATE caper_optimization)
caper_set_warnings(bench_srb_timing)

# Full-body optimization: a plain timing program over the shipped tasks.
add_executable(bench_full_body bench_full_body.cc)
target_link_libraries(bench_full_body PRIVATE caper_optimization)
caper_set_warnings(bench_full_body)

# Landing capacity of the A1's legs against an impact speed (benchmarks/RESULTS.md, "The double
# backflip's landing").
add_executable(landing_capacity landing_capacity.cc)
target_link_libraries(landing_capacity PRIVATE caper_models)
caper_set_warnings(landing_capacity)

# The Fig. 2 closed loop's real-time factor per plant integrator: a plain timing program.
add_executable(bench_closed_loop bench_closed_loop.cc)
target_link_libraries(bench_closed_loop PRIVATE caper_systems)
caper_set_warnings(bench_closed_loop)
