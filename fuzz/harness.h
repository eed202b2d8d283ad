#pragma once
// What benthic's fuzz targets share (docs/reliability.md, "Fuzzing"). Each target is one
// libFuzzer entry point, LLVMFuzzerTestOneInput, over a reader that a user's file reaches.
// The readers take paths, so the input is written to a file first; a reader may answer a
// malformed file only with BadInput (exit 2 in the tools). Anything else is a finding: a crash,
// a sanitizer report, or another exception escaping (InternalError, EnvironmentError,
// std::bad_alloc, a library's own exception), which Guard prints and turns into an abort so that
// libFuzzer keeps the input.
//
// Built two ways (fuzz/CMakeLists.txt): with clang's -fsanitize=fuzzer under BENTHIC_FUZZ
// (benchmarks/fuzz/run.sh), and in the plain build with replay_main.cc, so that ctest runs every
// seed and every input a fuzzer once crashed on (fuzz/regressions/<target>/).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace benthic::fuzz {

// A folder of this process for its input files (under TMPDIR, else /tmp), made once and
// removed at exit.
const std::string& ScratchDir();

// Writes `bytes` to ScratchDir()/name (replacing it) and returns the path.
std::string WriteInput(std::string_view bytes, const std::string& name);

// The input split at each kSeparator into at most `parts` pieces (the last keeps the rest);
// missing pieces are empty. Targets that read several files (a COLMAP model) take one input
// this way, and fuzz/make_seeds.cc joins real files with it.
inline constexpr std::string_view kSeparator = "\n==benthic-fuzz-next-file==\n";
std::vector<std::string_view> Split(std::string_view bytes, std::size_t parts);

// Runs `read`; returns normally when it succeeds or throws BadInput, aborts after printing
// `target` and the exception for anything else.
void Guard(const char* target, void (*read)(std::string_view bytes), std::string_view bytes);

}  // namespace benthic::fuzz
