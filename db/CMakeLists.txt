# tl_db: the SQLite store (schema, migrations, records, the recorder's store and the GUI's reader).
add_library(tl_db STATIC
  database.cpp
  migrations.cpp
  not_found.cpp
  queries.cpp
  raw_blob.cpp
  reader.cpp
  recorder.cpp
  reprocess.cpp
  records.cpp
  schema.cpp
  hashes.cpp
  sql_values.cpp
  store.cpp
  store_runs.cpp
  utc_time.cpp)
target_link_libraries(tl_db PUBLIC tl_common tl_sha256 SQLiteCpp SQLite::SQLite3
  nlohmann_json::nlohmann_json)
