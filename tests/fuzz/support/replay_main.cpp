// The normal build's stand-in for libFuzzer's driver: runs a fuzzer's LLVMFuzzerTestOneInput on
// every file under the folders given — the committed regression inputs and the seeds — so that
// `make test` replays them with gcc (and `make test-asan` under the sanitizers) without clang. A
// finding ends the process the way it would under libFuzzer (an exception the entry point does
// not document escapes, an Eigen assertion aborts), which fails the test; the file being run is
// printed first, so the failing input is named.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::size_t inputs = 0;
  for (int i = 1; i < argc; ++i) {
    const fs::path folder(argv[i]);
    if (!fs::is_directory(folder)) continue;  // git keeps no empty folder: a corpus may not exist yet
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
      if (!entry.is_regular_file()) continue;
      std::printf("input %s\n", entry.path().c_str());
      std::fflush(stdout);
      std::ifstream file(entry.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++inputs;
    }
  }
  std::printf("replayed %zu inputs\n", inputs);
  if (inputs == 0) {
    std::fprintf(stderr, "no input in any of the %d folders given\n", argc - 1);
    return 1;
  }
  return 0;
}
