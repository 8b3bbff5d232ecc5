// Recomputing a model file's checksums after an edit, so that tests and the fuzzer reach the
// structural rules and typed readers behind them. No test-framework dependency (the fuzzer links it).
#pragma once

#include <string>

namespace mnk::test {

// Recomputes the table and header checksums. Fields that point outside the buffer are left
// alone (the reader must refuse them anyway).
void reseal(std::string& file_bytes);

// Also recomputes the checksum of every section whose entry lies inside the buffer and whose
// payload does, so that damaged payloads reach the typed readers.
void reseal_all(std::string& file_bytes);

}  // namespace mnk::test
