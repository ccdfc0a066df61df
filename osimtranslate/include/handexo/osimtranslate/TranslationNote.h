#pragma once
/// \file
/// What a translation between an `.osim` model and a handexo model says besides the model: each
/// element it left out, each substitution (a muscle model approximated by another) and each
/// rename, with the line of the file it concerns (the `.osim`'s on import, the handexo file's on
/// export).

#include <string>
#include <vector>

#include "handexo/base/Diagnostics.h"

namespace handexo {

enum class TranslationNoteKind {
    LeftOut,      ///< OpenSim uses it, the handexo model does not hold it (an error with --strict)
    Substituted,  ///< represented by the closest handexo element (docs/opensim.md says which)
    Renamed,      ///< a component renamed so that names are unique in the handexo model
    DisplayOnly,  ///< drawing only (a mesh handexo cannot draw or find), left out; no error
};

struct TranslationNote {
    TranslationNoteKind kind = TranslationNoteKind::LeftOut;
    SourceLocation where;  ///< in the .osim file
    std::string element;   ///< the element translated ("Schutte1993Muscle", "GearTrain")
    std::string name;      ///< its name, if any
    std::string what;      ///< what it was and what became of it

    /// `FILE:LINE: warning: ELEMENT 'NAME': what`
    std::string str() const;
    /// The same as an error diagnostic (for --strict).
    Diagnostic diagnostic() const;
};

/// The notes of `kind` among `notes`.
std::vector<TranslationNote> notesOf(const std::vector<TranslationNote>& notes,
                                     TranslationNoteKind kind);

}  // namespace handexo
