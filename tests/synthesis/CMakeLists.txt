# Tests of src/synthesis (generic set, start pairs, synthesis from planted linkages).
