# SPDX-License-Identifier: BSD-3-Clause
physplan_add_test(test_metrics SOURCES test_metrics.cpp LIBS physplan::metrics physplan::testing_support)
