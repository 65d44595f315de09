// A policy model is trained with or without the stop-line rule of the policy driver (`--policy-stop-lines`), which is
// part of the model the policy drives in, not of the .imn file; its train.log records the choice. A command that
// drives the policy says so when it makes the other choice, so that a model is not scored silently under another rule.
#pragma once

#include <string>

namespace imin_app {

// Prints one note on stderr when `<model_path>.train.log` exists, parses, and records the other choice of
// --policy-stop-lines than `policy_stop_lines`; `command` names the command in the note. Silent otherwise.
void note_if_stop_lines_differ_from_training(const std::string& model_path, bool policy_stop_lines,
                                             const char* command);

}  // namespace imin_app
