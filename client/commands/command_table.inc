// Every `hopsweep` command, in the order --help lists them: adding a command is its file
// (commands/X_command.cc, with its AddX) and one line here. Each line:
//   HOPSWEEP_COMMAND(name, "--help line", program, AddX)
//   HOPSWEEP_COMMAND_ALSO(name, "--help line", program, AddX, also, AddY)
// `program` runs the command (every other program hands it there, with the same argv); `also`
// runs it too, with AddY's form (the form a program with every command uses). Which programs
// there are and what each loads: cli/command_table.h, docs/architecture.md ("Programs").
HOPSWEEP_COMMAND(sample, "Solve one passive gait and its energy bill", kHopsweep, AddSample)
// `optimum ID --db DB` (a stored sweep's optima) runs in hopsweep-analysis.
HOPSWEEP_COMMAND_ALSO(optimum, "Find the energy-optimal theta0 beside the paper's formulas", kHopsweep, AddOptimum,
                      kAnalysis, AddStoredOptimum)
HOPSWEEP_COMMAND(curve, "e_hat along a theta0 line, as in the paper's Fig. 3", kHopsweep, AddCurve)
HOPSWEEP_COMMAND(plan, "Validate a sweep spec; print its size and jobs", kHopsweep, AddPlan)
#if HOPSWEEP_WITH_DDS
HOPSWEEP_COMMAND(submit, "Submit a sweep spec to the coordinator", kSweeps, AddSubmit)
HOPSWEEP_COMMAND(watch, "Follow a sweep's progress until it ends (exit 3: ended incomplete)", kSweeps, AddWatch)
HOPSWEEP_COMMAND(status, "Coordinator, workers and sweeps now", kSweeps, AddStatus)
#endif
// list and query with --db read the database in hopsweep-results, else hand on to hopsweep-sweeps.
#if HOPSWEEP_WITH_DDS
HOPSWEEP_COMMAND_ALSO(list, "Every sweep with its counts", kResults, AddStoredList, kSweeps, AddList)
HOPSWEEP_COMMAND(cancel, "Cancel a running sweep", kSweeps, AddCancel)
HOPSWEEP_COMMAND(retry, "Run an incomplete sweep's quarantined jobs again", kSweeps, AddRetry)
HOPSWEEP_COMMAND_ALSO(query, "A sweep's samples, filtered", kResults, AddStoredQuery, kSweeps, AddQuery)
#else
HOPSWEEP_COMMAND(list, "Every sweep with its counts", kResults, AddStoredList)
HOPSWEEP_COMMAND(query, "A sweep's samples, filtered", kResults, AddStoredQuery)
#endif
HOPSWEEP_COMMAND(export, "Stream a stored sweep's samples as CSV or JSON lines, numbers exact", kResults, AddExport)
HOPSWEEP_COMMAND(invalidate, "Exclude a worker's stored results from reuse by later sweeps", kResults, AddInvalidate)
#if HOPSWEEP_WITH_DDS
HOPSWEEP_COMMAND(run, "Run a sweep here: embedded coordinator + local workers, then exit", kSweeps, AddRun)
// design SPEC --db runs on local workers (Fast DDS); design ID --db reads the database.
HOPSWEEP_COMMAND(design, "Optimise a robot's design: best parameters, theta0, e_hat, Pareto fronts (exit 3: none feasible)",
                 kSweeps, AddDesign)
#else
HOPSWEEP_COMMAND(design, "Optimise a robot's design: best parameters, theta0, e_hat, Pareto fronts (exit 3: none feasible)",
                 kAnalysis, AddDesign)
#endif
#if HOPSWEEP_WITH_SECURITY
HOPSWEEP_COMMAND(certs, "Make the CAs and identities of a secured domain (docs/security.md)", kSweeps, AddCerts)
#endif
HOPSWEEP_COMMAND(errors, "Table-1-style errors of the paper's formulas for every cell of a stored sweep", kAnalysis,
                 AddErrors)
HOPSWEEP_COMMAND(fit, "Fit a correction factor to a stored sweep's optima", kAnalysis, AddFit)
#if HOPSWEEP_WITH_PLOTS
HOPSWEEP_COMMAND(plot, "Draw one figure of a stored sweep to PNG or SVG", kAnalysis, AddPlot)
HOPSWEEP_COMMAND(report, "Write a self-contained HTML report of a sweep", kAnalysis, AddReport)
#endif
HOPSWEEP_COMMAND(predict, "theta0,opt predicted by a fit file at one robot", kAnalysis, AddPredict)
#if HOPSWEEP_WITH_DASHBOARD
HOPSWEEP_COMMAND(serve, "A live web dashboard of a results database", kServe, AddServe)
#endif
