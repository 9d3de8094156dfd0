# Step 6: the crawl of bridge (sim, lockstep) + wbc + planner on ground truth, judged by
# groove-scenario (limits in deploy/config/scenario.yaml, made strict here): 2 m on flat ground
# and 2 m in the 50° V-groove (μ_true 0.7, μ_controller 0.5), with the groove's terrain file given
# to the planner and without it (wall planes estimated from the footholds).
function(groove_crawl_test name domain)
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME ${name}
    COMMAND $<TARGET_FILE:groove-launch> ${CMAKE_CURRENT_SOURCE_DIR}/crawl.launch.yaml --domain ${domain}
            --out ${work_dir}/run
            --set scenario.distance_m=2.1 --set limits.min_distance_m=2.0 --set limits.require_crawl_end=true
            --set scenario.fail_on_limits=true ${ARGN}
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS multiprocess TIMEOUT 900)
endfunction()
groove_crawl_test(crawl_flat_2m 55 --set sim.terrain=terrain_flat.yaml)
groove_crawl_test(crawl_vgroove50_terrain_file_2m 56 --set sim.terrain=terrain_vgroove50.yaml
                  --set terrain.file=terrain_vgroove50.yaml)
groove_crawl_test(crawl_vgroove50_estimated_normals_2m 57 --set sim.terrain=terrain_vgroove50.yaml)

# Lockstep determinism: two launches of the same short groove crawl give identical figures.
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/crawl_lockstep_deterministic)
file(MAKE_DIRECTORY ${work_dir})
add_test(NAME crawl_lockstep_deterministic
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_run_twice.sh $<TARGET_FILE:groove-launch>
          ${CMAKE_CURRENT_SOURCE_DIR}/crawl.launch.yaml 59 --set sim.terrain=terrain_vgroove50.yaml
          --set scenario.distance_m=0.2
  WORKING_DIRECTORY ${work_dir})
set_tests_properties(crawl_lockstep_deterministic PROPERTIES LABELS multiprocess TIMEOUT 600)
