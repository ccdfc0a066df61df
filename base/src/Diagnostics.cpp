#include "handexo/base/Diagnostics.h"

#include <algorithm>
#include <sstream>

namespace handexo {

std::string Diagnostic::str() const {
    std::ostringstream out;
    if (!where.file.empty()) {
        out << where.file;
        if (where.line > 0) out << ':' << where.line;
        out << ": ";
    }
    out << "error: ";
    if (!componentType.empty()) {
        out << componentType;
        if (!componentName.empty()) out << " '" << componentName << "'";
        out << ": ";
    }
    out << message;
    return out.str();
}

void Diagnostics::error(const SourceLocation& where, const std::string& componentType,
                        const std::string& componentName, const std::string& message) {
    error(Diagnostic{where, componentType, componentName, message});
}

void Diagnostics::error(Diagnostic d) {
    if (full()) return;
    m_errors.push_back(std::move(d));
}

void Diagnostics::throwIfErrors() const {
    if (hasErrors()) throw InputError(m_errors);
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& ds) {
    std::string text;
    for (const auto& d : ds) {
        if (!text.empty()) text += '\n';
        text += d.str();
    }
    return text;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), m_diagnostics(std::move(diagnostics)) {}

namespace {
std::vector<Diagnostic> plainMessage(const std::string& message) {
    Diagnostic d;
    d.message = message;
    return {d};
}
}  // namespace

InputError::InputError(const std::string& message) : InputError(plainMessage(message)) {}

namespace {
std::vector<Diagnostic> oneDiagnostic(const SourceLocation& where, const std::string& type,
                                      const std::string& name, const std::string& message) {
    Diagnostic d;
    d.where = where;
    d.componentType = type;
    d.componentName = name;
    d.message = message;
    return {d};
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& componentType,
                       const std::string& componentName, const std::string& message)
    : InputError(oneDiagnostic(where, componentType, componentName, message)) {}

std::string closestName(const std::string& word, const std::vector<std::string>& candidates) {
    // case-insensitive Levenshtein distance
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        return s;
    };
    const std::string a = lower(word);
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const auto& candidate : candidates) {
        const std::string b = lower(candidate);
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t above = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
                diagonal = above;
            }
        }
        if (row[b.size()] < bestDistance) {
            bestDistance = row[b.size()];
            best = candidate;
        }
    }
    // accept up to a third of the word's length in edits (at least 2)
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
    return bestDistance <= limit ? best : std::string();
}

}  // namespace handexo
