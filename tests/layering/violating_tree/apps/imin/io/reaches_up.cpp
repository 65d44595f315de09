// Breaks the rule that io/ includes neither formats/ nor commands/.
#include "formats/run_spec.hpp"
#include "commands/train_command.hpp"
