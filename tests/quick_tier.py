"""The quick tier's rule: which tests are slow (marked ``slow`` as they are collected, by
:func:`mark_slow`, from ``conftest.py``).

``python -m pytest -m "not slow"`` runs the quick tier for development (well over half of the
tests, in under 3 minutes on 2 cores); the README's full command, which CI runs, runs
everything. A test is slow when it starts another program (LibreOffice, Gnumeric, a window:
their markers, or a fixture that runs one), loads a whole workbook into ``formulas``
(:data:`SLOW_FIXTURES`), or was measured over a second on its own (:data:`SLOW_TESTS`, each
of its parameters; measured with ``--durations=0`` on 2026-12-24, remeasure when the quick
tier grows past 3 minutes: tests/house/test_quick_tier.py says so).
"""

from __future__ import annotations

import pytest

__all__ = ["SLOW_FIXTURES", "SLOW_MARKERS", "SLOW_TESTS", "is_slow", "mark_slow"]

#: the markers of a test that runs another program
SLOW_MARKERS = frozenset({"libreoffice", "gnumeric"})
#: the fixtures that run another program or load a whole workbook into ``formulas``
SLOW_FIXTURES = frozenset({"saved_by_libreoffice", "saved_small", "engines"})
#: "module::test" measured over a second (its slowest parameter)
SLOW_TESTS = frozenset(
    {
        "test_engine_probes::test_every_function_the_generator_writes_is_probed",
        "test_compare::test_the_paired_spread_is_the_differences_own_not_the_two_added",
        "test_compare::test_a_plan_against_itself_differs_by_nothing_in_every_trial",
        "test_compare::test_compare_prints_each_plan_and_each_difference_and_json",
        "test_one_geometry::test_the_workbooks_area_is_the_blocks_formula_and_not_editable",
        "test_one_geometry::test_a_longer_corridor_never_flies_fewer_photos_or_strips",
        "test_unpriced::test_the_bid_covers_80_percent_of_all_trials_within_the_binomial_precision",
        "test_unpriced::test_the_workbook_counts_the_unpriced_and_the_bid_names_the_trials_run",
        "test_unpriced::test_a_bid_among_the_unpriced_trials_is_refused_with_the_reason",
        "test_cli::test_estimate_json_carries_every_answer_the_text_prints_at_the_bid_s_price",
        "test_bid::test_failed_export_leaves_no_file",
        "test_verify::test_one_jobs_returned_copies_are_compared_with_one_build",
        "test_bid::test_print_setup",
        "test_blocks::test_one_count_in_every_place_of_python",
        "test_blocks::test_the_block_is_carried_by_the_workbook",
        "test_blocks::test_the_readmes_block_and_its_scope",
        "test_cached_values::test_a_recorded_value_reaches_its_cell",
        "test_cached_values::test_large_trial_tables_save_no_array_value",
        "test_calibrated::test_a_calibrated_workbook_verifies_clean_and_a_forged_factor_does_not",
        "test_calibrated::test_a_loosened_factor_validation_is_a_finding",
        "test_calibrated::test_a_profile_learnt_from_the_ledger_prices_p80_bids_that_cover_80_percent",
        "test_calibrated::test_a_workbook_without_a_calibration_has_no_calibration_sheet",
        "test_calibrated::test_editing_a_factor_reprices_the_bid_at_once",
        "test_calibrated::test_gnumeric_recomputes_the_references_calibrated_bid",
        "test_calibrated::test_libreoffice_recomputes_the_records_scores_as_the_backtest",
        "test_calibrated::test_libreoffice_recomputes_the_references_calibrated_bid",
        "test_calibrated::test_the_round_trip_keeps_the_record",
        "test_calibrated::test_verify_says_plainly_what_a_calibrated_file_cannot_confirm",
        "test_chart_caches::test_verify_reports_a_forged_chart",
        "test_chart_shapes::test_a_chart_drawn_otherwise_is_a_finding_at_its_place",
        "test_chart_shapes::test_the_calibration_record_s_error_bars_removed_is_a_finding",
        "test_chart_shapes::test_the_committed_libreoffice_save_has_every_chart_as_the_generator_draws_it",
        "test_client_bid::test_no_zero_tax_line_and_no_zero_days",
        "test_client_bid::test_the_clients_address_and_attention_line",
        "test_client_bid::test_the_clients_workbook_is_the_bid_alone_as_values",
        "test_client_bid::test_the_firms_workbook_is_asked_for_by_name",
        "test_client_bid::test_the_risk_statement_is_the_firms_choice",
        "test_client_bid::test_the_scope_in_us_units",
        "test_commands_once::test_build_and_verify_load_neither_xlwings_nor_oletools",
        "test_commands_once::test_build_computes_once",
        "test_commands_once::test_the_counter_sees_a_second_run",
        "test_commands_once::test_the_module_check_sees_a_heavy_import",
        "test_commands_once::test_verify_of_a_file_computes_once",
        "test_first_project::test_the_block_survives_the_round_trip",
        "test_first_project::test_the_flight_plan_sheet_starts_from_the_scenario",
        "test_format_codes::test_every_format_libreoffice_rewrote_reads_as_the_generators",
        "test_fuzz_workbooks::test_a_damaged_part_is_refused_or_audited",
        "test_fuzz_workbooks::test_truncated_or_flipped_bytes_are_refused",
        "test_gnumeric_charts::test_every_chart_and_drawing_is_declared_at_its_root",
        "test_gps::test_camera_workbook_with_formulas",
        "test_history::test_calibrate_draws_its_picture",
        "test_history::test_from_ten_jobs_the_factors_intervals_hold_the_truth_about_nine_times_in_ten",
        "test_honest_edits::test_every_scenario_saved_by_gnumeric_verifies_clean",
        "test_honest_edits::test_gnumeric_edits_verify_clean",
        "test_montecarlo::test_progress_is_reported_in_chunks",
        "test_office_limits::test_excels_structural_rules_hold_for_the_other_builds",
        "test_office_limits::test_office_limits_hold",
        "test_office_limits::test_schema_valid_for_excel_2010",
        "test_office_limits::test_the_schema_check_sees_a_bad_part",
        "test_on_screen_text::test_frozen_panes_leave_the_table_in_view_on_a_laptop",
        "test_on_screen_text::test_no_bold_wrapped_header_breaks_a_word",
        "test_on_screen_text::test_no_label_is_cut_by_its_neighbour",
        "test_on_screen_text::test_no_number_shows_as_hashes",
        "test_on_screen_text::test_the_bid_s_firm_name_is_not_cut_at_its_row_s_foot",
        "test_on_screen_text::test_wrapped_text_fits_its_row_s_given_height",
        "test_precision::test_the_histogram_bins_start_and_step_on_round_amounts",
        "test_properties::test_a_value_is_accepted_or_refused_by_name",
        "test_readme::test_generated_blocks_are_fresh",
        "test_recalc_limits::test_a_hanging_libreoffice_is_killed_with_its_children",
        "test_risk::test_a_seed_beyond_the_generators_exact_range_is_refused_by_the_formulas",
        "test_risk::test_build_trials_option",
        "test_risk::test_edited_input_vectors_and_seeds",
        "test_risk::test_the_risk_sheets_percentile_of_your_choice",
        "test_risk_distributions::test_a_broken_distribution_number_is_a_finding_at_its_cell",
        "test_risk_distributions::test_a_distribution_that_breaks_its_rule_is_named_on_the_inputs_sheet",
        "test_risk_distributions::test_a_skewed_workbook_verifies_clean_and_a_forged_draw_does_not",
        "test_risk_distributions::test_editing_a_correlation_or_a_distributions_number_redraws_at_once",
        "test_risk_distributions::test_formulas_draws_the_references_trials",
        "test_risk_distributions::test_gnumeric_draws_the_references_trials",
        "test_risk_distributions::test_libreoffice_draws_the_references_trials",
        "test_risk_distributions::test_the_addin_draws_the_same_trials_from_the_sheets_cells",
        "test_roundtrip::test_build_from_an_old_workbook_keeps_inputs_and_metadata",
        "test_roundtrip::test_build_from_refuses_to_overwrite",
        "test_roundtrip::test_extract_never_overwrites_without_force",
        "test_roundtrip::test_extract_refuses_a_tampered_workbook_unless_forced",
        "test_roundtrip::test_extract_writes_the_edited_inputs",
        "test_same_bytes::test_a_build_with_lxml_and_one_without_are_the_same_bytes",
        "test_same_bytes::test_the_stated_time_is_the_only_difference_between_two_epochs",
        "test_saved_values_read::test_a_shared_string_s_result_falls_back_to_openpyxl",
        "test_saved_values_read::test_every_type_of_saved_value_reads_as_openpyxl_reads_it",
        "test_saved_values_read::test_what_the_census_holds_is_what_openpyxl_reads",
        "test_scenario_strict::test_any_value_is_a_problem_or_a_finite_estimate",
        "test_scenario_text::test_a_forged_line_in_the_text_never_reaches_the_extracted_values",
        "test_scenario_text::test_a_save_by_another_program_keeps_the_text",
        "test_scenario_text::test_a_text_too_long_to_keep_is_said_and_extract_uses_the_blank_template",
        "test_scenario_text::test_an_edit_made_in_libreoffice_comes_back_into_the_users_file",
        "test_scenario_text::test_extract_then_build_gives_the_same_file_and_the_same_workbook",
        "test_typed_fractions::test_a_fraction_shown_as_a_percent_verifies_clean_a_cost_does_not",
        "test_typed_fractions::test_no_editable_cell_reads_a_typed_number_as_a_percent",
        "test_units_kept::test_a_block_typed_in_miles_stays_in_miles",
        "test_units_kept::test_the_inputs_sheet_and_extract_keep_the_typed_units",
        "test_verify::test_a_bad_style_index_is_refused_not_a_traceback",
        "test_verify::test_a_fresh_workbook_is_clean",
        "test_verify::test_cli_folder_summary_and_junit",
        "test_verify::test_cli_json_and_exit_status",
        "test_verify::test_deleted_and_retargeted_names",
        "test_verify::test_deleted_rows",
        "test_verify::test_entity_bomb",
        "test_verify::test_formula_tampering",
        "test_verify::test_fraction_outside_its_range",
        "test_verify::test_input_cells",
        "test_verify::test_inserted_rows",
        "test_verify::test_macro_enabled",
        "test_verify::test_manual_calculation",
        "test_verify::test_renamed_sheet",
        "test_verify::test_risk_tampering_is_found_at_its_cell",
        "test_verify::test_what_the_xml_parser_forbids",
        "test_verify_against::test_a_folder_is_matched_by_name",
        "test_verify_against::test_each_change_is_named_with_its_effect_alone_and_together",
        "test_verify_against::test_nothing_changed_is_exit_0",
        "test_verify_against::test_the_text_report_lists_the_changes_in_money",
        "test_verify_bounds::test_a_file_at_the_limits_is_read",
        "test_verify_bounds::test_a_file_past_the_limits_is_refused_as_too_large_with_the_limit",
        "test_verify_bounds::test_a_file_with_findings_past_the_recompute_limit_keeps_its_findings",
        "test_verify_bounds::test_a_folder_with_formulas_nested_beyond_any_limit_is_reported_whole",
        "test_verify_bounds::test_the_text_report_lists_a_kind_s_findings_up_to_a_cap_and_json_all",
        "test_verify_bounds::test_without_libreoffice_a_file_with_findings_is_not_recomputed_and_says_so",
        "test_verify_elements::test_an_unknown_attribute_in_the_packages_plumbing_is_named_and_refused",
        "test_verify_elements::test_excel_s_extension_attributes_are_not_findings",
        "test_verify_elements::test_the_extensions_excel_writes_are_not_findings",
        "test_verify_elements::test_the_lists_hold_what_the_generator_writes",
        "test_verify_elements::test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
        "test_verify_reach::test_a_formula_outside_the_cells_reaching_outside_is_never_recomputed",
        "test_verify_reach::test_the_census_reads_every_formula_text_for_a_reach_outside",
        "test_verify_reach::test_the_quick_look_misses_nothing_the_parse_finds",
        "test_verify_saved::test_a_cell_written_twice_is_a_finding_whichever_copy_comes_first",
        "test_verify_saved::test_a_dated_bid_s_saved_dates_are_compared",
        "test_verify_saved::test_a_dated_build_verifies_clean",
        "test_verify_saved::test_a_refused_value_is_a_finding_at_its_cell_never_exit_0",
        "test_verify_saved::test_a_saved_number_in_another_syntax_is_a_finding_at_its_cell",
        "test_verify_saved::test_a_zip_entry_twice_is_refused_whichever_copy_comes_first",
        "test_verify_saved::test_an_undated_bid_s_saved_dates_are_checked_against_the_file_s_own",
        "test_verify_trust::test_a_formula_reaching_outside_is_never_recomputed",
        "test_verify_trust::test_a_tampered_fixture_is_caught",
        "test_verify_trust::test_an_unbalanced_formula_is_a_finding_not_a_traceback",
        "test_verify_trust::test_committed_files_saved_by_other_programs_verify_clean",
        "test_verify_trust::test_every_tamper_of_the_catalogue_is_found_at_its_cell",
        "test_verify_xlsm::test_a_damaged_vba_project_is_a_finding_not_a_traceback",
        "test_verify_xlsm::test_an_extra_stream_in_the_project_is_a_finding",
        "test_verify_xlsm::test_an_xlsm_holding_the_wrapper_alone_verifies_clean_and_is_not_changed",
        "test_verify_xlsm::test_anything_else_in_the_vba_project_is_a_finding",
        "test_verify_xlsm::test_the_wrapper_as_the_vba_editor_spaces_it_still_verifies",
        "test_verify_xlsm::test_the_wrapper_verify_accepts_is_what_the_pinned_xlwings_writes",
        "test_window_recalc::test_every_reading_of_an_array_from_outside_is_volatile",
        "test_workbook_build::test_a_scenario_is_built_beside_itself_not_over_the_default",
        "test_workbook_build::test_an_edited_workbook_is_kept",
        "test_workbook_build::test_committed_camera_workbook_is_current",
        "test_workbook_build::test_committed_workbook_is_what_the_generator_builds",
        "test_workbook_build::test_default_output_path",
        "test_workbook_build::test_never_overwrites_a_different_file_without_force",
        "test_workbook_build::test_rebuilding_the_same_content_is_allowed_and_leaves_the_file",
        "test_workbook_build::test_scenario_argument_and_warnings",
        "test_workbook_formulas::test_user_edits_recompute",
        "test_workbook_structure::test_only_classic_functions",
        "test_writes::test_a_folder_nobody_may_write_is_a_clear_error",
        "test_writes::test_a_parent_that_is_a_file_is_a_clear_error",
        "test_writes::test_an_input_of_the_run_is_never_the_output_even_with_force",
        "test_writes::test_metadata_that_looks_like_a_formula_is_written_as_text",
        "test_zoo::test_a_gnumeric_round_trip_verifies_clean",
        "test_zoo::test_build_verify_extract_and_build_again",
        "test_zoo::test_the_bid_total_is_the_same_everywhere",
    }
)


def is_slow(item: pytest.Item) -> bool:
    """Whether a collected test is slow by the rule above."""
    module = item.module.__name__.rpartition(".")[2] if item.module else ""
    name = getattr(item, "originalname", item.name)
    return bool(
        SLOW_MARKERS & {mark.name for mark in item.iter_markers()}
        or SLOW_FIXTURES & set(getattr(item, "fixturenames", ()))
        or f"{module}::{name}" in SLOW_TESTS
    )


def mark_slow(items: list[pytest.Item]) -> None:
    """Mark each slow test ``slow``."""
    for item in items:
        if is_slow(item):
            item.add_marker(pytest.mark.slow)
