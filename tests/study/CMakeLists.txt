# The study tools of issue 4: the sweep's sampler and determinism, the plots and the report.
acs_add_cpputest(study_sampling SOURCES test_sampling.cpp LIBS acs::sim)
