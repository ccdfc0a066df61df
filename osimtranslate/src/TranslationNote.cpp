#include "handexo/osimtranslate/TranslationNote.h"

namespace handexo {

std::string TranslationNote::str() const {
    std::string s;
    if (!where.file.empty())
        s += where.file + (where.line > 0 ? ":" + std::to_string(where.line) : "") + ": ";
    s += "warning: ";
    if (!element.empty()) s += element + (name.empty() ? "" : " '" + name + "'") + ": ";
    return s + what;
}

Diagnostic TranslationNote::diagnostic() const {
    return {where, element, name, what + " (--strict: an element left out is an error)"};
}

std::vector<TranslationNote> notesOf(const std::vector<TranslationNote>& notes,
                                     TranslationNoteKind kind) {
    std::vector<TranslationNote> out;
    for (const TranslationNote& n : notes)
        if (n.kind == kind) out.push_back(n);
    return out;
}

}  // namespace handexo
