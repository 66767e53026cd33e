hopsweep_add_test(worker/job_runner LIBS hopsweep_worker)
hopsweep_add_test(worker/worker_core LIBS hopsweep_worker)
hopsweep_add_test(worker/crash_journal LIBS hopsweep_worker)
