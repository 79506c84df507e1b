# Batch design (issue 17, docs/batch.md).
# Pieces without designs: pairs files, the ranking's top K, manifest JSON/CSV round trip,
# resume bookkeeping, a failing child process, the contact sheet.
zm_add_qtest(test_batch_manifest SOURCES test_batch_manifest.cpp LIBS zm_batch LABELS batch TIMEOUT 120)

# The real `zoomorph batch` on small default pairs: manifest, meshes, gallery, a failing
# pair, kill and resume without redoing a pair, two local jobs.
zm_add_qtest(test_batch_cli SOURCES test_batch_cli.cpp LIBS zm_batch LABELS batch TIMEOUT 1200)
add_dependencies(test_batch_cli zoomorph)
target_compile_definitions(test_batch_cli PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")

# Shapes labelled by manifest.csv only: a default base plus benchmark 381 (an animal by the
# manifest alone), annotated by the batch into OUT/.annotations, designed, reused on resume;
# skips with the reason when ../shared/data is absent.
zm_add_qtest(test_batch_autoannotate SOURCES test_batch_autoannotate.cpp LIBS zm_batch LABELS batch TIMEOUT 1500)
add_dependencies(test_batch_autoannotate zoomorph)
target_compile_definitions(test_batch_autoannotate PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")

# The same across three MPI ranks (mpirun --oversubscribe; as root it needs --allow-run-as-root).
if(ZM_HAVE_MPI)
  find_program(ZM_MPIRUN NAMES mpirun mpiexec)
  zm_add_qtest(test_batch_mpi SOURCES test_batch_mpi.cpp LIBS zm_batch LABELS batch TIMEOUT 1200)
  add_dependencies(test_batch_mpi zoomorph)
  target_compile_definitions(test_batch_mpi PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>" ZM_MPIRUN="${ZM_MPIRUN}")
  # A worker rank killed with SIGKILL mid-batch under mpirun --enable-recovery: only its pair
  # is lost, and run again by the other worker.
  zm_add_qtest(test_batch_mpi_recovery SOURCES test_batch_mpi_recovery.cpp LIBS zm_batch LABELS batch TIMEOUT 1200)
  add_dependencies(test_batch_mpi_recovery zoomorph)
  target_compile_definitions(test_batch_mpi_recovery PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>" ZM_MPIRUN="${ZM_MPIRUN}")
endif()

# The gallery page in a real headless browser (Debian's chromium): loads, every picture
# shows, sorting works; skips with the reason when chromium is not installed.
zm_add_qtest(test_batch_gallery SOURCES test_batch_gallery.cpp LIBS zm_batch LABELS batch TIMEOUT 300)

# The studio's File ▸ Open Batch: the Batch dock and opening a pair with its result.
if(TARGET zm_studio)
  zm_add_qtest(test_batch_studio SOURCES test_batch_studio.cpp LIBS zm_studio LABELS batch gui GUI TIMEOUT 300)
endif()
