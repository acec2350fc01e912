// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 13's random tree as a plugin: physplan-bench --plugin libmy_random_tree.so loads this
// library, and loading it runs the static registrar below, which registers "my-random-tree" in
// physplan-bench's own registry. Then --planners may name it, and every worker has it.
// [tutorial:my_plugin]
#include "../random_tree.hpp"

namespace {
const bool registered = (register_random_tree(), true);  // runs when the library is loaded
}  // namespace
// [/tutorial:my_plugin]
