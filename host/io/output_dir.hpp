// The output folder a command writes into (--out, --setup): created with its parents if missing.
#pragma once

#include <filesystem>

namespace dualeye {

// Returns `dir`; InputError "<dir>: cannot create folder: <why>" when it cannot be made.
std::filesystem::path make_output_dir(const std::filesystem::path& dir);

}  // namespace dualeye
