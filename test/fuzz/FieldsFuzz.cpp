/// \file FieldsFuzz.cpp
/// \brief libFuzzer target for the particle field-file readers of io/fields:
/// readScalarField, readVectorField, readLabelField and readParticles.
///
/// Each input is written to a file (the readers take paths) and read by the three single
/// field readers; any input may be rejected with wcsph::Error, anything else escaping, a
/// crash, a hang or a leak is a bug. A field that reads must survive a write/read round
/// trip bitwise (binary) and to 17 digits (ascii). The input then replaces one file of a
/// small valid particle folder (ascii or binary, chosen by the input size) and the folder
/// is read with readParticles, which adds the cross-file checks (equal counts, kinds,
/// duplicate ids). The seed corpus is corpus/fields/ (ascii and binary files of each class).

#include "core/Error.hpp"
#include "io/fields/ParticleFields.hpp"
#include "particles/ParticleSet.hpp"

#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcsph;

namespace {

const std::array<const char*, 8> kFieldNames = {"positions", "U",    "rho", "p",
                                                "mass",      "kind", "id",  "mirror"};

void writeBytes(const fs::path& file, const std::string& bytes) {
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!os) {
        std::fprintf(stderr, "FieldsFuzz: cannot write %s\n", file.c_str());
        std::abort();
    }
}

std::string readBytes(const fs::path& file) {
    std::ifstream is(file, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

/// The scratch folder of this process and two valid particle folders (ascii, binary).
struct Scratch {
    fs::path root;
    fs::path input;
    std::array<fs::path, 2> dirs;
    std::array<std::array<std::string, 8>, 2> originals;

    Scratch() {
        const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm")
                                                           : fs::temp_directory_path();
        root = base / ("wcsph-fieldsFuzz-" + std::to_string(static_cast<long>(getpid())));
        fs::remove_all(root);
        fs::create_directories(root);
        input = root / "input";

        ParticleSet ps;
        const std::size_t n = 4;
        for (std::size_t i = 0; i < n; ++i) {
            ps.position.emplace_back(0.01 * static_cast<double>(i), 0.005);
            ps.velocity.emplace_back(0.5, 0.0);
            ps.rho.push_back(1000.0 + static_cast<double>(i));
            ps.p.push_back(10.0 * static_cast<double>(i));
            ps.mass.push_back(0.1);
            ps.kind.push_back(i == 0 ? ParticleKind::wall : ParticleKind::fluid);
            ps.id.push_back(static_cast<Label>(i));
            ps.mirror.emplace_back(0.0, 0.0);
        }
        for (int k = 0; k < 2; ++k) {
            dirs[k] = root / (k == 0 ? "ascii" : "binary") / "particles";
            io::FieldWriteOptions opt;
            opt.format = k == 0 ? io::WriteFormat::ascii : io::WriteFormat::binary;
            opt.precision = 17;
            io::writeParticles(dirs[k], ps, opt);
            for (std::size_t f = 0; f < kFieldNames.size(); ++f) {
                originals[k][f] = readBytes(dirs[k] / kFieldNames[f]);
            }
        }
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
};

Scratch& scratch() {
    static Scratch s;
    return s;
}

[[noreturn]] void bug(const char* what) {
    std::fprintf(stderr, "FieldsFuzz: %s\n", what);
    std::abort();
}

/// Write 'v' in both formats and read it back: binary must be bitwise, ascii with 17
/// digits too (17 significant digits round-trip every double).
template <class T, class Write, class Read>
void roundTrip(const std::vector<T>& v, Write write, Read read) {
    for (const io::WriteFormat format : {io::WriteFormat::binary, io::WriteFormat::ascii}) {
        io::FieldWriteOptions opt;
        opt.format = format;
        opt.precision = 17;
        const fs::path file = scratch().root / "roundTrip";
        write(file, v, opt);
        const std::vector<T> back = read(file);
        if (back.size() != v.size()) {
            bug("round trip changed the count");
        }
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (std::memcmp(&back[i], &v[i], sizeof(T)) != 0 && !(back[i] == v[i])) {
                bug("round trip changed a value");
            }
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Scratch& s = scratch();
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    writeBytes(s.input, bytes);

    try {
        const auto v = io::readScalarField(s.input);
        roundTrip(v, io::writeScalarField, io::readScalarField);
    } catch (const Error&) {
    }
    try {
        const auto v = io::readVectorField(s.input);
        roundTrip(v, io::writeVectorField, io::readVectorField);
    } catch (const Error&) {
    }
    try {
        const auto v = io::readLabelField(s.input);
        roundTrip(v, io::writeLabelField, io::readLabelField);
    } catch (const Error&) {
    }
    (void)io::fieldValueLine(s.input, size % 7);

    // One file of a valid particle folder replaced by the input.
    const std::size_t k = (size / 8) % 2;
    const std::size_t f = size % kFieldNames.size();
    const fs::path target = s.dirs[k] / kFieldNames[f];
    writeBytes(target, bytes);
    try {
        const ParticleSet ps = io::readParticles(s.dirs[k]);
        ps.checkConsistent("FieldsFuzz");
    } catch (const Error&) {
    }
    writeBytes(target, s.originals[k][f]);
    return 0;
}
