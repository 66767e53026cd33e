# The `hopsweep` command line and the dashboard: one library per folder, in layers (each
# includes only those below it; tests/client/layers_test.sh checks, docs/architecture.md draws it):
#   output     tables, number text, progress lines: the formats every layer prints in
#   analysis   typed options -> run -> typed result (optima, errors, fits); no flags, no printing
#   design     a robot design's search (nlopt) over per-cell optimum evaluations; typed spec -> run
#              (its figures' data, hopsweep_design_figures, above plot)
#   plot       figures from analysis results (PLplot)
#   report     the HTML report's pages and tables from analysis results and figures
#   remote     the coordinator's control topic, and the local workers of `run` (Fast DDS)
#   certs      the CAs and identities of a secured domain (OpenSSL)
#   netcdf     a sweep's grid as a CF NetCDF-4 file (libnetcdf), below the commands
#   serve      the web dashboard over analysis, design, plot, report, the store and remote (cpp-httplib)
#   cli        the command table, the runner and the flags every program shares
#   commands   one file per command: flags into typed options, one call, output
#   programs   the thin mains
#
# One command for the user, several programs behind it, each linking only what its commands
# need (commands/command_table.inc says which command runs where; docs/architecture.md, "Programs"):
#   hopsweep           sample, optimum, curve, plan, --help: the science core and specs
#   hopsweep-results   query --db, list --db, export: + SQLite (a database read directly)
#   hopsweep-sweeps    submit, watch, status, list, cancel, query, run, certs: + Fast DDS, SQLite, OpenSSL
#   hopsweep-analysis  optimum ID, errors, fit, plot, report, predict: + SQLite, SuiteSparse, PLplot
#   hopsweep-serve     serve: the web dashboard (client/serve/) + cpp-httplib
add_subdirectory(output)
add_subdirectory(analysis)
add_subdirectory(design)
if(HOPSWEEP_WITH_PLOTS)
  add_subdirectory(plot)
  add_subdirectory(report)
endif()
if(HOPSWEEP_WITH_DDS)
  add_subdirectory(remote)
endif()
if(HOPSWEEP_WITH_SECURITY)
  add_subdirectory(certs)
endif()
add_subdirectory(netcdf)
if(HOPSWEEP_WITH_DASHBOARD)
  add_subdirectory(serve)
endif()
add_subdirectory(cli)
add_subdirectory(commands)
add_subdirectory(programs)
