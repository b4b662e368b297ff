/// \file ReplayMain.cpp
/// \brief A main() for a libFuzzer target without libFuzzer: runs LLVMFuzzerTestOneInput on
/// every file given (or every file of the folders given), once. The normal build links it
/// with the fuzz targets to replay the seed corpus and the regression inputs (crashes the
/// fuzzers found, test/fuzz/regressions/<name>/) as plain CTest tests, so that a fixed
/// crash stays fixed in every build, the sanitizer build included, without clang.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const fs::path p(argv[i]);
        if (fs::is_directory(p)) {
            for (const auto& e : fs::directory_iterator(p)) {
                if (e.is_regular_file()) {
                    files.push_back(e.path());
                }
            }
        } else if (fs::is_regular_file(p)) {
            files.push_back(p);
        } else {
            std::fprintf(stderr, "replay: no such file or folder: %s\n", argv[i]);
            return 1;
        }
    }
    for (const fs::path& f : files) {
        std::ifstream is(f, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(is)),
                                std::istreambuf_iterator<char>());
        std::printf("replay %s (%zu bytes)\n", f.c_str(), bytes.size());
        std::fflush(stdout);
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("replayed %zu inputs: no crash\n", files.size());
    return files.empty() ? 1 : 0;
}
