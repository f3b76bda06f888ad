# auv_campaign: campaigns, every labelled controller entry on one generated scenario set: the
# campaign file, the runs delivered in order to a rows file that resumes, and the statistics
# (bootstrap intervals, paired comparisons). Stands on the evaluation layer alone (no NLopt).
add_library(auv_campaign
    src/campaign_job.cpp
    src/campaign_run.cpp
    src/statistics.cpp
    src/summary.cpp)
add_library(auvtune::campaign ALIAS auv_campaign)
target_include_directories(auv_campaign
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auv_campaign PUBLIC auvtune::eval auvtune::core PRIVATE $<BUILD_INTERFACE:auv_warnings>)
set_target_properties(auv_campaign PROPERTIES EXPORT_NAME campaign)
