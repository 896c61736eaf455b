# The verdicts of docs/model.md §10 on synthetic tracks against the static aircraft (egress, miss
# distance, tail clearance, envelope, recontact, line fouling) and the hull against brute force.
tres_test_dir(judge_verdicts LIBS tres::judge tres::assets tres_test_support)
