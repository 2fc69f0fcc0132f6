//! Each class of bad scene gets its own clear message, naming the file, the
//! line and column, and what was expected.

use gimbal::scene::{Scene, SceneError};

/// The error message for `text` read as `bad.toml`.
fn error(text: &str) -> String {
    match Scene::parse("bad.toml", text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_message(text: &str, starts: &str, contains: &[&str]) {
    let message = error(text);
    assert!(message.starts_with(starts), "expected `{starts}...`, got: {message}");
    for part in contains {
        assert!(message.contains(part), "expected `{part}` in: {message}");
    }
}

fn object(transform: &str) -> String {
    format!("[[object]]\nname = \"f\"\ntransform = [{transform}]\n")
}

#[test]
fn toml_syntax_errors_give_line_and_column() {
    assert_message("[camera]\neye = [1, 2, 3]\nfov = 40deg\n", "bad.toml:3:", &[]);
    assert_message("[output]\nsize = [10, 10\n", "bad.toml:2:", &[]);
    // Column counts characters, not bytes.
    assert_message("# é\n[camera]\nnear = \"x\"\n", "bad.toml:3:8:", &["invalid type"]);
}

#[test]
fn unknown_keys_are_errors_that_list_the_valid_ones() {
    assert_message(
        "[[object]]\nname = \"f\"\ncolour = \"#ffffff\"\n",
        "bad.toml:3:1: unknown field `colour`",
        &["`color`"],
    );
    assert_message("[output]\nsise = [1, 1]\n", "bad.toml:2:1: unknown field `sise`", &["`size`"]);
    assert_message("[outptu]\n", "bad.toml:1:", &["unknown field `outptu`", "`output`"]);
    assert_message(
        "[[object]]\nname = \"f\"\n[animation]\nframes = 2\n[[animation.track]]\ntarget = \"f\"\nproperty = \"rotation\"\nkeys = [{ frame = 0, quaternion = [0, 0, 0, 1] }]\n",
        "bad.toml:8:",
        &["unknown field `quaternion`", "`quat`"],
    );
    assert_message(
        "[[object]]\nname = \"f\"\nshading = \"phongg\"\n",
        "bad.toml:3:11:",
        &["phongg", "`phong`"],
    );
}

#[test]
fn an_unknown_op_suggests_the_nearest_valid_one() {
    assert_message(
        &object("\"translate 1 0 0\", \"rotat-x 30deg\""),
        "bad.toml:3:33: object `f`:",
        &["rotat-x", "rotate-x"],
    );
}

#[test]
fn wrong_arity_says_what_the_op_takes() {
    let message = error(&object("\"translate 1 0\""));
    assert!(message.starts_with("bad.toml:3:14: object `f`:"), "{message}");
    assert!(message.contains("translate 1 0"), "{message}");
    assert!(message.contains("takes 3 values") && message.contains("X Y Z"), "{message}");
}

#[test]
fn a_missing_mesh_is_named_relative_to_the_scene() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("scenes")).unwrap();
    let path = dir.path().join("scenes").join("s.toml");
    std::fs::write(&path, "[[object]]\nname = \"f\"\nmesh = \"../meshes/nope.obj\"\n").unwrap();
    let message = Scene::load(&path).unwrap_err().to_string();
    assert!(
        message.starts_with(&format!(
            "{}:3:8: object `f`: mesh `../meshes/nope.obj` does not exist",
            path.display()
        )),
        "{message}"
    );
    assert!(message.contains("relative to the scene file's folder"), "{message}");
    let resolved = dir.path().join("scenes").join("../meshes/nope.obj");
    assert!(message.contains(&resolved.display().to_string()), "{message}");
}

#[test]
fn a_broken_mesh_names_the_object_and_the_obj_line() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("broken.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n").unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, "[[object]]\nname = \"f\"\nmesh = \"broken.obj\"\n").unwrap();
    let message = Scene::load(&path).unwrap_err().to_string();
    assert!(message.starts_with(&format!("{}:3:8: object `f`: ", path.display())), "{message}");
    assert!(message.contains("broken.obj") && message.contains('3'), "{message}");
}

#[test]
fn a_problem_with_a_default_value_names_the_file_alone() {
    // `far` is left at its default 100, so the error has no line to point at.
    assert_message("[camera]\nnear = 200\n", "bad.toml: far (100) must be greater than near (200)", &[]);
}

#[test]
fn a_zero_axis_names_the_object() {
    assert_message(
        &object("\"axis 0 0 0 30deg\""),
        "bad.toml:3:14: object `f`:",
        &["axis 0 0 0 30deg", "zero"],
    );
    let key = "[[object]]\nname = \"spinner\"\n[animation]\nframes = 2\n[[animation.track]]\ntarget = \"spinner\"\nproperty = \"rotation\"\nkeys = [{ frame = 0, axis = [0, 0, 0], angle = \"10deg\" }]\n";
    assert_message(key, "bad.toml:8:", &["rotation axis has zero length"]);
}

#[test]
fn singular_and_dependent_transforms_name_the_object() {
    assert_message(&object("\"scale 0 1 1\""), "bad.toml:3:14: object `f`: its transform is singular", &[]);
    let dependent = error(&object("\"basis 1 0 0  2 0 0  0 0 1\""));
    assert!(dependent.starts_with("bad.toml:3:14: object `f`:"), "{dependent}");
}

#[test]
fn parent_cycles_are_reported() {
    let text = "[[object]]\nname = \"a\"\nparent = \"c\"\n[[object]]\nname = \"b\"\nparent = \"a\"\n[[object]]\nname = \"c\"\nparent = \"b\"\n";
    assert_message(text, "bad.toml:3:10: parent cycle: a → c → b → a", &[]);
    assert_message("[[object]]\nname = \"a\"\nparent = \"a\"\n", "bad.toml:3:10: parent cycle: a → a", &[]);
}

#[test]
fn names_must_resolve_and_be_unique() {
    let text = "[[object]]\nname = \"base\"\n[[object]]\nname = \"arm\"\nparent = \"bsae\"\n";
    assert_message(text, "bad.toml:5:10: object `arm`: no object named `bsae`", &["did you mean `base`?"]);
    assert_message(
        "[[object]]\nname = \"a\"\n[[object]]\nname = \"a\"\n",
        "bad.toml:4:8: duplicate object name `a` (first used on line 2)",
        &[],
    );
    assert_message("[[object]]\nname = \"camera\"\n", "bad.toml:2:8:", &["reserved"]);
    assert_message(
        "[[object]]\nname = \"f\"\nprimitive = \"cueb\"\n",
        "bad.toml:3:13: object `f`: unknown primitive `cueb`, did you mean `cube`?",
        &[],
    );
    assert_message(
        "[[object]]\nname = \"f\"\nprimitive = \"cube\"\nmesh = \"x.obj\"\n",
        "bad.toml:3:13:",
        &["both `mesh` and `primitive`"],
    );
}

#[test]
fn output_camera_and_light_values_are_checked() {
    assert_message("[output]\nsize = [0, 10]\n", "bad.toml:2:8: image size 0×10", &[]);
    assert_message("[output]\nssaa = 3\n", "bad.toml:2:8: ssaa must be 1, 4 or 16", &[]);
    assert_message("[output]\nbackground = \"red\"\n", "bad.toml:2:14: background must be", &["#rrggbb"]);
    assert_message("[camera]\nfov = \"40\"\n", "bad.toml:2:7:", &["unit", "30deg"]);
    assert_message("[camera]\nfov = \"180deg\"\n", "bad.toml:2:7: fov must be between", &[]);
    assert_message("[camera]\nfov = \"40deg\"\northo = 3.0\n", "bad.toml:3:9: give either `fov`", &[]);
    assert_message(
        "[camera]\neye = [0, 0, 0]\n",
        "bad.toml:2:7: the camera eye and target are the same point",
        &[],
    );
    assert_message("[camera]\neye = [0, 5, 0]\n", "bad.toml:", &["up vector"]);
    assert_message("[camera]\neye = [nan, 0, 1]\n", "bad.toml:2:7: the camera eye must be finite", &[]);
    assert_message(
        "[camera]\nnear = 2.0\nfar = 1.0\n",
        "bad.toml:3:7: far (1) must be greater than near (2)",
        &[],
    );
    assert_message(
        "[[light]]\nkind = \"directional\"\n",
        "bad.toml:1:1: a directional light needs `direction",
        &[],
    );
    assert_message(
        "[[light]]\nkind = \"point\"\nposition = [0, 1, 0]\ndirection = [0, 1, 0]\n",
        "bad.toml:4:13: a point light takes no `direction`",
        &[],
    );
    assert_message(
        "[[light]]\nkind = \"ambient\"\ncolor = \"#fff\"\n",
        "bad.toml:3:9: expected a color as #rrggbb",
        &[],
    );
    assert_message(
        "[[light]]\nkind = \"ambient\"\nintensity = -1\n",
        "bad.toml:3:13: intensity must not be negative",
        &[],
    );
}

#[test]
fn animation_keys_are_checked() {
    let track = |body: &str| {
        format!(
            "[[object]]\nname = \"f\"\n[animation]\nframes = 10\n[[animation.track]]\ntarget = \"f\"\n{body}"
        )
    };
    assert_message(
        &track("property = \"translation\"\nkeys = [{ frame = 10, value = [0, 0, 0] }]\n"),
        "bad.toml:8:19:",
        &["key frame 10 is outside the animation's frames 0..10"],
    );
    assert_message(
        &track(
            "property = \"translation\"\nkeys = [{ frame = 5, value = [0, 0, 0] }, { frame = 5, value = [1, 0, 0] }]\n",
        ),
        "bad.toml:8:",
        &["key frames must increase: 5 comes after 5"],
    );
    assert_message(
        &track("property = \"translation\"\nkeys = [{ frame = 0, quat = [0, 0, 0, 1] }]\n"),
        "bad.toml:8:",
        &["`quat` does not belong", "value = [x, y, z]"],
    );
    assert_message(
        &track("property = \"rotation\"\nkeys = [{ frame = 0, axis = [0, 1, 0] }]\n"),
        "bad.toml:8:",
        &["a rotation key takes one of"],
    );
    assert_message(
        &track("property = \"rotation\"\nkeys = [{ frame = 0, quat = [0, 0, 0, 2] }]\n"),
        "bad.toml:8:",
        &["not unit length", "norm is 2"],
    );
    assert_message(
        &track("property = \"rotation\"\nkeys = [{ frame = 0, euler = \"abc 1deg 2deg 3deg\" }]\n"),
        "bad.toml:8:",
        &["unknown Euler order `abc`"],
    );
    assert_message(
        &track(
            "property = \"rotation\"\ninterpolation = \"euler\"\nkeys = [{ frame = 0, quat = [0, 0, 0, 1] }]\n",
        ),
        "bad.toml:9:",
        &["needs every key to be an `euler` triple"],
    );
    assert_message(
        &track("property = \"scale\"\ninterpolation = \"slerp\"\nkeys = [{ frame = 0, uniform = 2 }]\n"),
        "bad.toml:8:",
        &["rotation tracks only"],
    );
    assert_message(&track("property = \"scale\"\nkeys = []\n"), "bad.toml:5:", &["at least one key"]);
    let camera = "[animation]\nframes = 2\n[[animation.track]]\ntarget = \"camera\"\nproperty = \"scale\"\nkeys = [{ frame = 0, uniform = 2 }]\n";
    assert_message(camera, "bad.toml:4:10: the camera has no scale", &[]);
    let unknown = "[[object]]\nname = \"plane\"\n[animation]\nframes = 2\n[[animation.track]]\ntarget = \"plnae\"\nproperty = \"scale\"\nkeys = [{ frame = 0, uniform = 2 }]\n";
    assert_message(unknown, "bad.toml:6:10: no object named `plnae` to animate, did you mean `plane`?", &[]);
    let twice = track(
        "property = \"scale\"\nkeys = [{ frame = 0, uniform = 2 }]\n[[animation.track]]\ntarget = \"f\"\nproperty = \"scale\"\nkeys = [{ frame = 0, uniform = 3 }]\n",
    );
    assert_message(&twice, "bad.toml:10:10: a second scale track for `f` (the first is on line 5)", &[]);
    assert_message("[animation]\nframes = 0\n", "bad.toml:2:10: frames must be 1..=100000", &[]);
    // What goes wrong only between keys is caught before rendering.
    let through_zero = track(
        "property = \"rotation\"\ninterpolation = \"lerp\"\nkeys = [{ frame = 0, quat = [0, 0, 0, 1] }, { frame = 2, quat = [0, 0, 0, -1] }]\n",
    );
    assert_message(&through_zero, "bad.toml:6:10: at frame 1:", &["zero"]);
    let through_target = "[animation]\nframes = 3\n[[animation.track]]\ntarget = \"camera\"\nproperty = \"translation\"\n\
        keys = [{ frame = 0, value = [0, 0, 5] }, { frame = 2, value = [0, 0, -5] }]\n";
    assert_message(through_target, "bad.toml:4:10: at frame 1 the animated camera fails:", &[]);
}

#[test]
fn an_unreadable_scene_names_its_path() {
    let error = Scene::load("no/such/scene.toml").unwrap_err();
    assert!(matches!(error, SceneError::Read { .. }));
    assert!(error.to_string().starts_with("cannot read scene no/such/scene.toml:"), "{error}");
}
