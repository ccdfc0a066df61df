#pragma once
/// \file
/// User-facing error reporting: every problem in an input file is reported as
/// `FILE:LINE: error: COMPONENT 'NAME': message`, several are collected before reading stops, and
/// they reach the caller as one InputError.

#include <stdexcept>
#include <string>
#include <vector>

namespace handexo {

/// Where a piece of input came from. `line` is 1-based; 0 means "no line" (e.g. a whole file).
struct SourceLocation {
    std::string file;
    int line = 0;
};

/// One problem found in the input, attributable to a component (type and name) where possible.
struct Diagnostic {
    SourceLocation where;
    std::string componentType;  ///< e.g. "HillMuscle"; empty for file-level problems
    std::string componentName;  ///< e.g. "FDP"; may be empty
    std::string message;        ///< what is wrong and what was expected

    /// `FILE:LINE: error: TYPE 'NAME': message` (parts that are unknown are left out).
    std::string str() const;
};

/// Collects diagnostics while a file is read or a model is checked. Reading goes on after an error
/// so that one run reports as many problems as possible, up to `maxErrors`.
class Diagnostics {
public:
    explicit Diagnostics(std::size_t maxErrors = 50) : m_maxErrors(maxErrors) {}

    void error(const SourceLocation& where, const std::string& componentType,
               const std::string& componentName, const std::string& message);
    void error(Diagnostic d);

    bool hasErrors() const { return !m_errors.empty(); }
    bool full() const { return m_errors.size() >= m_maxErrors; }
    const std::vector<Diagnostic>& errors() const { return m_errors; }

    /// Throws InputError with every collected diagnostic if there is at least one.
    void throwIfErrors() const;

private:
    std::size_t m_maxErrors;
    std::vector<Diagnostic> m_errors;
};

/// Thrown for input a user can fix (bad file, bad value). what() holds every diagnostic, one a
/// line.
class InputError : public std::runtime_error {
public:
    explicit InputError(std::vector<Diagnostic> diagnostics);
    /// A single problem without a file location (e.g. a bad command-line value).
    explicit InputError(const std::string& message);
    /// A single problem at a location, attributed to a component (type and name may be empty).
    InputError(const SourceLocation& where, const std::string& componentType,
               const std::string& componentName, const std::string& message);
    const std::vector<Diagnostic>& diagnostics() const { return m_diagnostics; }

private:
    std::vector<Diagnostic> m_diagnostics;
};

/// The candidate closest to `word` by edit distance, or "" when none is reasonably close.
std::string closestName(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace handexo
