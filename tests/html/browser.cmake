# report.html opened in Debian's headless Chromium (tests/html/browser_check.py): one CTest
# case per folder kind; each skips (exit 77) when chromium or the plotting library is absent.
foreach(kind run compare campaign tune falsify no-assets)
  add_test(NAME html.browser.${kind}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/html/browser_check.py
                   --quadtwist $<TARGET_FILE:quadtwist_cli> --kind ${kind}
                   --shots ${PROJECT_BINARY_DIR}/html-screenshots)
  set_tests_properties(html.browser.${kind} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS browser)
endforeach()
