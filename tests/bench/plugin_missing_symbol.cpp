// SPDX-License-Identifier: BSD-3-Clause
// A plugin that needs a symbol physplan-bench does not have (as one built against another
// physplan would): physplan-bench --plugin must refuse it with dlerror's "undefined symbol",
// naming the plugin, and exit 2.
extern "C" int physplan_test_symbol_nobody_defines();

namespace {
const int needed = physplan_test_symbol_nobody_defines();
}  // namespace
