# libFuzzer target for the notebook as `db check` opens it (clang only; ./run fuzz runs it).
# The store's sources are compiled in so that they are instrumented too; SQLite itself is not.
set(TL_FUZZ_DB_SOURCES
  database.cpp hashes.cpp migrations.cpp queries.cpp raw_blob.cpp records.cpp schema.cpp
  sql_values.cpp store.cpp store_runs.cpp utc_time.cpp)
list(TRANSFORM TL_FUZZ_DB_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/db/)

add_executable(fuzz_db_check fuzz_db_check.cpp ${TL_FUZZ_DB_SOURCES})
tl_fuzz_target(fuzz_db_check)
target_link_libraries(fuzz_db_check PRIVATE tl_db_fixtures)
