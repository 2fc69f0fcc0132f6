//! Every enum a user names by a word parses from, prints as, and is listed by
//! one table: scene files, the command line and error messages agree.

use gimbal::keyword::Keyword;
use gimbal::overlay::HiddenLines;
use gimbal::passes::Raster;
use gimbal::raster::{Cull, Shading, Ssaa};
use gimbal::scene::Scene;
use gimbal::scene::animation::{Interpolation, Timing};

fn round_trips<T>()
where
    T: Keyword + std::str::FromStr + std::fmt::Display + std::fmt::Debug,
    <T as std::str::FromStr>::Err: std::fmt::Debug,
{
    let words: Vec<&str> = T::KEYWORDS.iter().map(|(word, _)| *word).collect();
    for (word, value) in T::KEYWORDS {
        assert_eq!(word.parse::<T>().unwrap(), *value, "{word}");
        assert_eq!(value.to_string(), *word);
        assert_eq!(words.iter().filter(|w| *w == word).count(), 1, "{word} listed twice");
    }
    assert!("no-such-word".parse::<T>().is_err());
}

#[test]
fn every_keyword_parses_and_prints_back() {
    round_trips::<Shading>();
    round_trips::<Cull>();
    round_trips::<HiddenLines>();
    round_trips::<Raster>();
    round_trips::<Interpolation>();
    round_trips::<Timing>();
}

#[test]
fn the_defaults_scenes_and_the_cli_share_are_the_first_listed_where_documented() {
    assert_eq!(Shading::default(), Shading::Phong);
    assert_eq!(Cull::default(), Cull::Back);
    assert_eq!(HiddenLines::default(), HiddenLines::Removed);
    assert_eq!(Interpolation::default(), Interpolation::Slerp);
    assert_eq!(Timing::default(), Timing::Linear);
}

#[test]
fn samples_per_pixel_are_one_table() {
    for ssaa in Ssaa::ALL {
        assert_eq!(Ssaa::from_samples(ssaa.samples()), Some(ssaa));
        assert_eq!(ssaa.samples().to_string().parse::<Ssaa>(), Ok(ssaa));
    }
    assert_eq!(Ssaa::ALL.map(Ssaa::samples), [1, 4, 16]);
    assert!(Ssaa::from_samples(2).is_none());
    assert!("8".parse::<Ssaa>().unwrap_err().contains("1, 4 or 16"));
}

#[test]
fn a_scene_names_the_bad_word_where_it_stands_and_suggests_the_near_one() {
    let source = "[[object]]\nprimitive = \"cube\"\nshading = \"gourad\"\n";
    let error = Scene::parse("s.toml", source).unwrap_err().to_string();
    assert!(error.starts_with("s.toml:3:11: unknown shading `gourad`; did you mean `gouraud`?"), "{error}");
    let source = "[[object]]\nprimitive = \"cube\"\n\n[animation]\nframes = 2\n\n[[animation.track]]\ntarget = \"cube\"\nproperty = \"rotation\"\ntiming = \"ease\"\nkeys = [{ frame = 0, quat = [0, 0, 0, 1] }]\n";
    let error = Scene::parse("s.toml", source).unwrap_err().to_string();
    assert!(error.contains("unknown timing `ease`") && error.contains("linear, ease-in-out"), "{error}");
}
