//! The central tabs and their titles at three widths (full, medium, a phone's).

use super::i18n::tr;

/// The central tabs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Tab {
    /// The paper's four panels and the road.
    TimeHistories,
    /// A measured accelerometer record: per-axis plots, ISO 2631-1 figures, the model.
    Record,
    /// Seat stiffness × damping comfort map (extras).
    TuningMap,
    /// Frequency response (extras).
    FrequencyResponse,
    /// Mode shapes (extras).
    Modes,
    /// Animated car (extras).
    Animation,
    /// About the model (extras).
    About,
}

impl Tab {
    /// All tabs, in order.
    pub const ALL: [Tab; 7] = [
        Tab::TimeHistories,
        Tab::Record,
        Tab::TuningMap,
        Tab::FrequencyResponse,
        Tab::Modes,
        Tab::Animation,
        Tab::About,
    ];

    /// The tab's English title, never translated (the JS handle's `layout()` JSON).
    pub fn name(self) -> &'static str {
        match self {
            Tab::TimeHistories => "Time histories",
            Tab::Record => "Record",
            Tab::TuningMap => "Seat tuning map",
            Tab::FrequencyResponse => "Frequency response",
            Tab::Modes => "Modes",
            Tab::Animation => "Animation",
            Tab::About => "About the model",
        }
    }

    /// The tab's title, in the page's language.
    pub fn label(self) -> &'static str {
        match self {
            Tab::TimeHistories => tr("Time histories"),
            Tab::Record => tr("Record"),
            Tab::TuningMap => tr("Seat tuning map"),
            Tab::FrequencyResponse => tr("Frequency response"),
            Tab::Modes => tr("Modes"),
            Tab::Animation => tr("Animation"),
            Tab::About => tr("About the model"),
        }
    }

    /// The tab's title where the full ones do not fit on one row (the full title on hover).
    pub fn medium_label(self) -> &'static str {
        match self {
            Tab::TuningMap => tr("Tuning map"),
            Tab::About => tr("About"),
            other => other.label(),
        }
    }

    /// The tab's title on a phone (the full title on hover).
    pub fn short_label(self) -> &'static str {
        match self {
            Tab::TimeHistories => tr("Time"),
            Tab::TuningMap => tr("Tuning"),
            Tab::FrequencyResponse => tr("FRF"),
            Tab::Modes => tr("Modes"),
            Tab::Animation => tr("Animate"),
            Tab::Record => tr("Record"),
            Tab::About => tr("About"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::{Lang, install, set_current};

    #[test]
    fn titles_follow_the_language_and_the_name_stays_english() {
        install(
            Lang::De,
            r#"{"Modes": "Eigenformen", "Seat tuning map": "Sitzabstimmung"}"#,
        )
        .unwrap();
        set_current(Lang::De);
        assert_eq!(Tab::Modes.label(), "Eigenformen");
        assert_eq!(Tab::Modes.short_label(), "Eigenformen");
        assert_eq!(Tab::TuningMap.label(), "Sitzabstimmung");
        // Not in the table: English.
        assert_eq!(Tab::TuningMap.medium_label(), "Tuning map");
        assert_eq!(Tab::TuningMap.name(), "Seat tuning map");
        set_current(Lang::En);
        assert_eq!(Tab::Modes.label(), "Modes");
        for t in Tab::ALL {
            assert_eq!(t.label(), t.name());
        }
    }
}
