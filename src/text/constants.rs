//! The math face's OpenType MATH constants: where TeX's font parameters live in
//! an OpenType font (script sizes, script shifts, the math axis, fraction and
//! radical rules), converted to ems once.

use super::fonts::LoadedFace;

/// The MATH table's constants, in em.
pub(crate) struct Constants {
    pub(crate) script_scale: f32,
    pub(crate) script_script_scale: f32,
    pub(crate) axis_height: f32,
    pub(crate) sup_shift_up: f32,
    pub(crate) sup_bottom_min: f32,
    pub(crate) sup_baseline_drop_max: f32,
    pub(crate) sub_shift_down: f32,
    pub(crate) sub_top_max: f32,
    pub(crate) sub_baseline_drop_min: f32,
    pub(crate) sub_sup_gap_min: f32,
    pub(crate) space_after_script: f32,
    pub(crate) fraction_rule: f32,
    pub(crate) numerator_shift_up: f32,
    pub(crate) denominator_shift_down: f32,
    pub(crate) numerator_gap_min: f32,
    pub(crate) denominator_gap_min: f32,
    pub(crate) radical_gap: f32,
    pub(crate) radical_rule: f32,
    pub(crate) radical_extra_ascender: f32,
    pub(crate) accent_base_height: f32,
    pub(crate) overbar_gap: f32,
    pub(crate) overbar_rule: f32,
    pub(crate) overbar_extra: f32,
}

impl Constants {
    /// The math face's constants; TeX's Computer Modern values if the table were missing.
    pub(crate) fn read(math: &LoadedFace) -> Self {
        let em = |v: ttf_parser::math::MathValue| f32::from(v.value) / math.units_per_em;
        match math.face.tables().math.and_then(|m| m.constants) {
            Some(c) => Self {
                script_scale: f32::from(c.script_percent_scale_down()) / 100.0,
                script_script_scale: f32::from(c.script_script_percent_scale_down()) / 100.0,
                axis_height: em(c.axis_height()),
                sup_shift_up: em(c.superscript_shift_up()),
                sup_bottom_min: em(c.superscript_bottom_min()),
                sup_baseline_drop_max: em(c.superscript_baseline_drop_max()),
                sub_shift_down: em(c.subscript_shift_down()),
                sub_top_max: em(c.subscript_top_max()),
                sub_baseline_drop_min: em(c.subscript_baseline_drop_min()),
                sub_sup_gap_min: em(c.sub_superscript_gap_min()),
                space_after_script: em(c.space_after_script()),
                fraction_rule: em(c.fraction_rule_thickness()),
                numerator_shift_up: em(c.fraction_numerator_shift_up()),
                denominator_shift_down: em(c.fraction_denominator_shift_down()),
                numerator_gap_min: em(c.fraction_numerator_gap_min()),
                denominator_gap_min: em(c.fraction_denominator_gap_min()),
                radical_gap: em(c.radical_vertical_gap()),
                radical_rule: em(c.radical_rule_thickness()),
                radical_extra_ascender: em(c.radical_extra_ascender()),
                accent_base_height: em(c.accent_base_height()),
                overbar_gap: em(c.overbar_vertical_gap()),
                overbar_rule: em(c.overbar_rule_thickness()),
                overbar_extra: em(c.overbar_extra_ascender()),
            },
            None => Self::computer_modern(),
        }
    }

    /// cmsy10/cmex10's parameters (The TeXbook, appendix G), in em.
    fn computer_modern() -> Self {
        Self {
            script_scale: 0.7,
            script_script_scale: 0.5,
            axis_height: 0.25,
            sup_shift_up: 0.363,
            sup_bottom_min: 0.108,
            sup_baseline_drop_max: 0.386,
            sub_shift_down: 0.15,
            sub_top_max: 0.345,
            sub_baseline_drop_min: 0.05,
            sub_sup_gap_min: 0.16,
            space_after_script: 0.05,
            fraction_rule: 0.04,
            numerator_shift_up: 0.394,
            denominator_shift_down: 0.345,
            numerator_gap_min: 0.04,
            denominator_gap_min: 0.04,
            radical_gap: 0.05,
            radical_rule: 0.04,
            radical_extra_ascender: 0.04,
            accent_base_height: 0.431,
            overbar_gap: 0.12,
            overbar_rule: 0.04,
            overbar_extra: 0.04,
        }
    }
}
