// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace callipack::commands {

/// Every mergeable undo command's id (QUndoCommand::id()). One enum for the whole program so
/// ids never collide; commands that never merge return -1.
enum class CommandId : int {
    MoveLetter = 1,
    RotateLetter,
    ScaleLetter,
    ContainerSettings,
    EditSubregionPath,
    EditGlyphOutline,
    StyleParameter,
    StageParameters,
    LetterStyles,
    NudgeLetters,
};

} // namespace callipack::commands
