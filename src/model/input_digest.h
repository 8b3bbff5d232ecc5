// A fingerprint of the shared data a model is built from (ANSUR II tables and split, every
// MakeHuman hm08 file), stored in the model's provenance so that a check can tell whether a
// committed model was built from the data and with the settings the current code would use.
#pragma once

#include <string>

namespace mnk::model {

// xxh64 over the sorted relative paths and xxh64 of the contents of data/ansur2/*.csv and
// every file under data/makehuman-hm08, as 16 hex digits. NotFoundError when a folder is
// missing, IoError when a file cannot be read.
std::string shared_inputs_digest(const std::string& shared_dir);

}  // namespace mnk::model
