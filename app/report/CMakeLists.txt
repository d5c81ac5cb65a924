# Campaign report: the HTML page (and its figures) written from a campaign's JSON
# document, shared by `spudlab-cli campaign` and the GUI's report page.
add_library(spudlab_report STATIC campaign_report.cpp campaign_figures.cpp report_pdf.cpp)
target_link_libraries(spudlab_report PUBLIC spudlab_plot spudlab_core)
target_include_directories(spudlab_report PUBLIC ${PROJECT_SOURCE_DIR})
