# Integration and fault tests: real processes, real DDS, a real database, each in a private
# network namespace (needs root, as on CI) and on a DDS domain of its own, assigned in
# tests/dds_domains.txt (with the benchmark scripts'); this file reads it and refuses a domain
# given twice or a neighbour's domain + 1 (each test also uses domain + 1).
file(STRINGS ${PROJECT_SOURCE_DIR}/tests/dds_domains.txt HOPSWEEP_DOMAIN_LINES REGEX "^[a-z]")
set(HOPSWEEP_DOMAINS_TAKEN)
foreach(line IN LISTS HOPSWEEP_DOMAIN_LINES)
  string(REGEX MATCH "^([a-z0-9_.]+)[ \t]+([0-9]+)" _ "${line}")
  set(domain ${CMAKE_MATCH_2})
  math(EXPR next "${domain} + 1")
  if("${domain}" IN_LIST HOPSWEEP_DOMAINS_TAKEN OR "${next}" IN_LIST HOPSWEEP_DOMAINS_TAKEN)
    message(FATAL_ERROR "tests/dds_domains.txt: ${CMAKE_MATCH_1}'s domain ${domain} (or ${next}) is taken")
  endif()
  list(APPEND HOPSWEEP_DOMAINS_TAKEN ${domain} ${next})
  set(HOPSWEEP_DOMAIN_${CMAKE_MATCH_1} ${domain})
endforeach()

set(HOPSWEEP_IT_ENV
  HOPSWEEP=$<TARGET_FILE:hopsweep>
  HOPSWEEP_COORDINATOR=$<TARGET_FILE:hopsweep-coordinator>
  HOPSWEEP_WORKER=$<TARGET_FILE:hopsweep-worker>
  HOPSWEEP_INJECT=$<TARGET_FILE:hopsweep_inject>
  HOPSWEEP_UNCHECKED_COORDINATOR=$<TARGET_FILE:hopsweep_unchecked_coordinator>
  HOPSWEEP_SQLITE_EXTENSION=$<TARGET_FILE:hopsweep_sqlite>
  HOPSWEEP_POISON_WORKER=$<TARGET_FILE:hopsweep_poison_worker>
  HOPSWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR})
add_executable(hopsweep_inject inject.cc inject_control.cc inject_insiders.cc inject_jobs.cc inject_roles.cc)
target_include_directories(hopsweep_inject PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_inject PRIVATE hopsweep_dds hopsweep_protocol hopsweep_model hopsweep_spec hopsweep_warnings)
add_executable(hopsweep_poison_worker poison_worker.cc)
target_link_libraries(hopsweep_poison_worker PRIVATE hopsweep_worker hopsweep_warnings)
add_executable(hopsweep_unchecked_coordinator unchecked_coordinator.cc)
target_link_libraries(hopsweep_unchecked_coordinator PRIVATE hopsweep_coordinator hopsweep_warnings)

# hopsweep_add_integration_test(NAME LABELS ...): NAME_test.sh in a private network namespace.
function(hopsweep_add_integration_test name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_test(NAME integration.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in-netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.sh)
  set_tests_properties(integration.${name} PROPERTIES
    ENVIRONMENT "${HOPSWEEP_IT_ENV};HOPSWEEP_DOMAIN=${HOPSWEEP_DOMAIN_${name}}" TIMEOUT 600
    LABELS "integration;${ARG_LABELS}")
endfunction()
hopsweep_add_integration_test(run)
hopsweep_add_integration_test(kill_worker LABELS fault)
hopsweep_add_integration_test(kill_coordinator LABELS fault)
hopsweep_add_integration_test(pause_worker LABELS fault)
hopsweep_add_integration_test(bad_spec)
hopsweep_add_integration_test(malformed LABELS fault)
hopsweep_add_integration_test(client)
hopsweep_add_integration_test(multihost)
hopsweep_add_integration_test(disk_full LABELS fault)
hopsweep_add_integration_test(secure_multihost LABELS security)
hopsweep_add_integration_test(secure_roles LABELS security)
hopsweep_add_integration_test(secure_intruders LABELS security)
hopsweep_add_integration_test(secure_revoke LABELS security)
hopsweep_add_integration_test(secure_replies LABELS security)
hopsweep_add_integration_test(quota LABELS security)
hopsweep_add_integration_test(netcdf)
hopsweep_add_integration_test(retry LABELS fault)  # a quarantined job, `incomplete`, `retry`
hopsweep_add_integration_test(design LABELS fault)  # a design on the fleet: reuse, resume, design ID
hopsweep_add_integration_test(design_remote LABELS fault)  # a design on a running coordinator, restarted mid-search
hopsweep_add_integration_test(fault_combo LABELS fault)  # the issue's six faults; domain + 1: its fault-free run
# Alone: its waste is measured in CPU time against a fault-free run, which a test on the other
# core would make noisier than the 5 % bound.
set_tests_properties(integration.fault_combo PROPERTIES RUN_SERIAL TRUE)
hopsweep_add_integration_test(poison_job LABELS fault)
hopsweep_add_integration_test(secure_insiders LABELS security)
hopsweep_add_integration_test(secure_claims LABELS security)  # made-up worker ids claiming crashes after a restart
hopsweep_add_integration_test(verify LABELS security)  # [verify] against a lying worker; invalidate
hopsweep_add_integration_test(k8s_profile)  # its discovery server serves domain 0 in the namespace
if(HOPSWEEP_WITH_DASHBOARD)
  hopsweep_add_integration_test(serve LABELS browser)
  hopsweep_add_integration_test(serve_explore LABELS browser)  # the interactive plots
endif()
if(HOPSWEEP_WITH_PLOTS)  # it draws the premium figure and the report
  hopsweep_add_integration_test(stability)
  hopsweep_add_integration_test(report_browser LABELS browser)  # the main job's report read in Chromium
endif()

# Workers started by a real one-node Slurm cluster the test starts itself. Slurm's daemons
# cannot run inside `unshare -n` (/work/shared/TOOLCHAIN.md), so this one runs in the machine's
# own network namespace: the daemons bind to 127.0.0.1 only, and every hopsweep process keeps
# to the loopback-only profile on a DDS domain of this test (and domain + 1 for its fault-free
# run). Where Slurm cannot run it fails, with the reason (never a silent skip).
# The fleet in containers (podman), each in a network namespace the test makes; the DDS
# traffic never leaves them (domain 0 of the discovery-server phase exists only there). It runs
# in the machine's own namespace so that, on a cold cache, mmdebstrap can fetch the base image's
# Debian packages (/var/cache/hopsweep/container afterwards); podman gets no network of its own.
# Exit 77: podman absent. 600 s: about 2 min when the base is cached, plus a cold mmdebstrap.
add_test(NAME integration.container
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration.container PROPERTIES
  ENVIRONMENT "${HOPSWEEP_IT_ENV};HOPSWEEP_DOMAIN=${HOPSWEEP_DOMAIN_container}" TIMEOUT 600
  SKIP_RETURN_CODE 77 LABELS "integration;containers")

add_test(NAME integration.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration.slurm PROPERTIES
  ENVIRONMENT "${HOPSWEEP_IT_ENV};HOPSWEEP_DOMAIN=${HOPSWEEP_DOMAIN_slurm}" TIMEOUT 900
  LABELS "integration;slurm")
