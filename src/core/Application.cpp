#include "core/Application.hpp"

#include "core/Error.hpp"

#include <omp.h>

#include <charconv>
#include <exception>
#include <iostream>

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
    omp_set_num_threads(n);
}

void Application::printFatal(std::ostream& err, const std::string& message, bool internal) {
    err << "\n--> wcsph FATAL ERROR" << (internal ? " (internal)" : "") << ":\n"
        << message << "\n\nwcsph exiting\n";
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
        printBanner(args_);
        return body(args_);
    } catch (const Error& e) {
        return fail(e.what(), false);
    } catch (const std::exception& e) {
        return fail(e.what(), true);
    } catch (...) {
        return fail("unknown exception", true);
    }
}

} // namespace wcsph
