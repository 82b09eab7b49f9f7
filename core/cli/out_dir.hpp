// The output folder of a run: checked before anything is computed, created
// only when something is about to be written (INTERFACE.md: bad input
// writes nothing, so validation never creates the folder).
#pragma once

#include <string>

namespace drum {

// Throws InputError (one line naming the option and the path) when DIR can
// neither be used nor created: it or an ancestor is a regular file, or the
// nearest existing ancestor is not writable. Writability is probed with a
// temporary file that is removed at once (access() lies for root and /proc).
void check_output_dir(const std::string& dir, const std::string& option = "--out");

// Creates DIR and its parents; InputError if that fails.
void create_output_dir(const std::string& dir, const std::string& option = "--out");

}  // namespace drum
