zm_add_qtest(test_annotate SOURCES test_annotate.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 1200)
zm_add_qtest(test_annotate_upright SOURCES test_annotate_upright.cpp LIBS zm_annotate zm_library zm_catalog LABELS annotate TIMEOUT 1200)
zm_add_qtest(test_annotate_naming SOURCES test_annotate_naming.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 1200)
