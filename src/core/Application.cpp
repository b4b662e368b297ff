#include "core/Application.hpp"

#include "core/Error.hpp"
#include "core/Limits.hpp"

#include <omp.h>

#include <charconv>
#include <filesystem>
#include <exception>
#include <iostream>
#include <regex>
#include <system_error>

namespace wcsph {

Application::Application(int argc, char** argv, std::string name, std::string description)
    : args_(argc, argv, std::move(name), std::move(description)) {}

void Application::addThreadsOption() {
    args_.addOption("-threads", "N", "number of OpenMP threads (default: OMP_NUM_THREADS)");
    threads_ = true;
}

void Application::applyThreads() const {
    if (!threads_ || !args_.found("-threads")) {
        return;
    }
    const std::string t = args_.get("-threads");
    int n = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || n < 1) {
        throw ArgumentError("-threads: expected a positive integer, found '" + t +
                            "'\nSee '" + args_.appName() + " -help' for usage");
    }
    if (n > limits::maxThreads) {
        throw ArgumentError("-threads: " + t + " is more than the limit " +
                            std::to_string(limits::maxThreads) + " (this machine has " +
                            std::to_string(omp_get_num_procs()) + " cores)\nSee '" +
                            args_.appName() + " -help' for usage");
    }
    omp_set_num_threads(n);
}

std::string Application::userMessage(const std::string& message) {
    // The hidden temporaries of io::TimeFolder and of the atomic file writes
    // ('.0.01.tmp-1234', '.time.tmp-1234') are named by their final name in messages.
    static const std::regex tmp(R"(\.([^/\s':]+)\.(tmp|old)-[0-9]+)");
    return std::regex_replace(message, tmp, "$1");
}

void Application::printFatal(std::ostream& err, const std::string& message, bool internal) {
    err << "\n--> wcsph FATAL ERROR" << (internal ? " (internal)" : "") << ":\n"
        << userMessage(message) << "\n\nwcsph exiting\n";
}

void Application::checkCase() const {
    if (!args_.found("-case")) {
        return;
    }
    const std::filesystem::path c = args_.casePath();
    std::error_code ec;
    const auto st = std::filesystem::status(c, ec);
    if (st.type() == std::filesystem::file_type::not_found) {
        return; // the first file read names the missing case
    }
    if (!std::filesystem::is_directory(st)) {
        throw ArgumentError("-case: '" + args_.get("-case") + "' is not a directory\nSee '" +
                            args_.appName() + " -help' for usage");
    }
}

int Application::run(const Body& body) {
    // One ladder for every application: a wcsph::Error is the user's to fix (exit 1), any
    // other exception is ours (exit 2). Library code throws and never exits.
    const auto fail = [](const char* what, bool internal) {
        std::cout.flush();
        printFatal(std::cerr, what, internal);
        return internal ? exitInternal : exitFailure;
    };
    try {
        if (args_.parseOrThrow()) {
            std::cout << args_.usage() << std::flush;
            return exitSuccess;
        }
        applyThreads();
        checkCase();
        printBanner(args_);
        return body(args_);
    } catch (const Error& e) {
        return fail(e.what(), false);
    } catch (const std::filesystem::filesystem_error& e) {
        // A file-system refusal (read-only case, a plain file where a folder belongs) is
        // the user's to fix, not a bug: name the path and the reason.
        std::string m = e.path1().empty() ? std::string(e.what())
                                          : e.path1().string() + ": " + e.code().message();
        if (e.code() == std::errc::permission_denied ||
            e.code() == std::errc::read_only_file_system) {
            m += " (is the case folder read-only?)";
        }
        return fail(m.c_str(), false);
    } catch (const std::exception& e) {
        return fail(e.what(), true);
    } catch (...) {
        return fail("unknown exception", true);
    }
}

} // namespace wcsph
