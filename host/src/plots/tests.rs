//! The figures on a synthetic run whose answer is known: the leading wheelset's creep
//! force factor oscillates at 23.5 Hz on the high rail and 47 Hz on the low rail over the
//! curve body; each wheel has its own level, so a panel showing the wrong wheel shows.

use std::f64::consts::PI;
use std::path::PathBuf;

use railslip_core::alignment::CurveDirection;

use super::*;
use crate::HostError;

const SAMPLE_HZ: f64 = 2000.0;
const SPEED_MPS: f64 = 50.0 / 3.6;
/// 50 km/h over 0.685 m sleepers (the paper's 20.3 Hz).
const SLEEPER_HZ: f64 = SPEED_MPS / 0.685;
const HIGH_HZ: f64 = 23.5;
const LOW_HZ: f64 = 47.0;

/// Owned columns of a synthetic run, 60 m at 50 km/h.
struct Synthetic {
    distance_m: Vec<f64>,
    creep: Vec<Vec<f64>>,
    saturation: Vec<Vec<f64>>,
    /// Per wheel, the tread and flange points' own creep force factors: wheel 1 (the
    /// leading high wheel) in two-point contact, shared 0.4 : 0.7 of its creep force
    /// factor; every other wheel on its tread alone, with a flange column of zeros.
    points: Vec<[Vec<f64>; 2]>,
    curve_body_m: [(f64, f64); WHEELSETS],
}

/// The tread and flange shares of the two-point wheel's creep force factor.
const POINT_SHARES: [f64; 2] = [0.4, 0.7];

/// Mean creep force factor of wheel `w` (0‥7): distinct per wheel.
fn level(w: usize) -> f64 {
    0.05 + 0.02 * w as f64
}

/// Oscillation of wheel `w` at time `t` inside the curve body: the leading wheelset's
/// right wheel (high rail of a left-hand curve) at 23.5 Hz, its left wheel at 47 Hz, the
/// others none.
fn oscillation(w: usize, t: f64) -> f64 {
    match w {
        1 => 0.05 * (2.0 * PI * HIGH_HZ * t).sin(),
        0 => 0.03 * (2.0 * PI * LOW_HZ * t).sin(),
        _ => 0.0,
    }
}

impl Synthetic {
    fn new() -> Self {
        let n = (60.0 / SPEED_MPS * SAMPLE_HZ) as usize;
        let time_s: Vec<f64> = (0..n).map(|i| i as f64 / SAMPLE_HZ).collect();
        let distance_m: Vec<f64> = time_s.iter().map(|t| 5.0 + SPEED_MPS * t).collect();
        // Wheelset w runs on the arc 1.7 m later than the one before it (car-body distance).
        let curve_body_m = std::array::from_fn(|w| (20.0 + 1.7 * w as f64, 50.0 + 1.7 * w as f64));
        let creep: Vec<Vec<f64>> = (0..8)
            .map(|w| {
                let (from, to) = curve_body_m[w / 2];
                time_s
                    .iter()
                    .zip(&distance_m)
                    .map(|(&t, &d)| {
                        let inside = d >= from && d <= to;
                        level(w) + if inside { oscillation(w, t) } else { 0.0 }
                    })
                    .collect()
            })
            .collect();
        let saturation = (0..8)
            .map(|w| {
                distance_m
                    .iter()
                    .map(|d| 0.3 + 0.01 * w as f64 + 1e-4 * d)
                    .collect()
            })
            .collect();
        let points = creep
            .iter()
            .enumerate()
            .map(|(w, c)| {
                let shares = if w == 1 { POINT_SHARES } else { [1.0, 0.0] };
                shares.map(|k| c.iter().map(|x| k * x).collect())
            })
            .collect();
        Self {
            distance_m,
            creep,
            saturation,
            points,
            curve_body_m,
        }
    }

    fn series(&self) -> RunSeries<'_> {
        RunSeries {
            scenario: "synthetic-240m",
            distance_m: &self.distance_m,
            sample_hz: SAMPLE_HZ,
            speed_mps: SPEED_MPS,
            creep_force_factor: std::array::from_fn(|w| self.creep[w].as_slice()),
            saturation_value: std::array::from_fn(|w| self.saturation[w].as_slice()),
            point_creep_force_factor: std::array::from_fn(|w| {
                [self.points[w][0].as_slice(), self.points[w][1].as_slice()]
            }),
            direction: CurveDirection::Left,
            curve_body_m: self.curve_body_m,
            sleeper_passing_hz: SLEEPER_HZ,
            dominant_band_hz: (5.0, 200.0),
        }
    }
}

/// A fresh, empty directory for one test's files.
fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railslip-plots-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn max_y(line: &Line) -> f64 {
    line.points.iter().map(|p| p.1).fold(f64::MIN, f64::max)
}

fn min_y(line: &Line) -> f64 {
    line.points.iter().map(|p| p.1).fold(f64::MAX, f64::min)
}

#[test]
fn the_high_rail_follows_the_curve_hand() {
    let run = Synthetic::new();
    let mut s = run.series();
    assert_eq!(
        s.wheel_index(0, Rail::High),
        1,
        "left-hand curve: right rail high"
    );
    assert_eq!(s.wheel_index(0, Rail::Low), 0);
    assert_eq!(s.wheel_index(3, Rail::High), 7);
    s.direction = CurveDirection::Right;
    assert_eq!(s.wheel_index(0, Rail::High), 0);
    assert_eq!(s.wheel_index(1, Rail::Low), 3);
}

/// Panels (a)–(d) show wheels 1R, 1L, 2R, 2L (high, low of the leading then the trailing
/// wheelset), each with its own curve body shaded, on one shared y range.
#[test]
fn distance_panels_show_the_right_wheels() {
    let run = Synthetic::new();
    let f = distance_figure(&run.series());
    assert_eq!((f.stem, f.grid, f.panels.len()), ("creep-force", (2, 2), 4));
    assert!(f.title.contains("synthetic-240m"), "{}", f.title);
    for (panel, (wheel, amplitude)) in
        f.panels
            .iter()
            .zip([(1, 0.05), (0, 0.03), (3, 0.0), (2, 0.0)])
    {
        let creep = &panel.lines[0];
        assert_eq!(creep.label, "creep force factor");
        assert!(
            (max_y(creep) - (level(wheel) + amplitude)).abs() < 1e-3,
            "{}",
            panel.caption
        );
        assert!(
            (min_y(creep) - (level(wheel) - amplitude)).abs() < 1e-3,
            "{}",
            panel.caption
        );
        let saturation = &panel.lines[1];
        assert!((min_y(saturation) - (0.3 + 0.01 * wheel as f64 + 5e-4)).abs() < 1e-9);
        assert_eq!(panel.y_range, f.panels[0].y_range);
        assert_eq!(panel.bands[0].from, run.curve_body_m[wheel / 2].0);
        assert_eq!(panel.bands[0].to, run.curve_body_m[wheel / 2].1);
        // Decimated for drawing, but never more than two points per bucket.
        assert!(creep.points.len() <= 1400, "{}", creep.points.len());
    }
    assert!(
        f.panels[0]
            .caption
            .starts_with("(a) leading wheelset 1, high rail")
    );
    assert!(
        f.panels[3]
            .caption
            .starts_with("(d) trailing wheelset 2, low rail")
    );
    let (y0, y1) = f.panels[0].y_range;
    assert!(y0 == 0.0 && y1 > 0.3 + 0.07 + 0.06, "{y1}");
}

/// A two-point wheel's panel shows each point's force beside the wheel's, at the shares
/// the data carry; a one-point wheel's shows the wheel's alone.
#[test]
fn a_two_point_wheel_shows_each_point() {
    let data = Synthetic::new();
    let f = distance_figure(&data.series());
    let (high, low) = (&f.panels[0], &f.panels[1]);
    assert_eq!((high.lines.len(), low.lines.len()), (4, 2));
    let wheel_max = max_y(&high.lines[0]);
    for (line, share) in high.lines[2..].iter().zip(POINT_SHARES) {
        assert!(
            (max_y(line) - share * wheel_max).abs() < 1e-12,
            "{}",
            line.label
        );
    }
}

#[test]
fn zoom_is_4_m_in_the_middle_of_the_leading_curve_body() {
    let run = Synthetic::new();
    let mut s = run.series();
    // The wheels' own lines only: the y range below is theirs (the points' lines are
    // `a_two_point_wheel_shows_each_point`'s).
    s.point_creep_force_factor[1] = [&[], &[]];
    assert_eq!(zoom_window_m(&s), (33.0, 37.0));
    let f = zoom_figure(&s);
    assert_eq!((f.stem, f.grid), ("creep-force-zoom", (2, 1)));
    for panel in &f.panels {
        assert_eq!(panel.x_range, (33.0, 37.0));
        let xs: Vec<f64> = panel.lines[0].points.iter().map(|p| p.0).collect();
        assert!(xs[0] >= 33.0 && xs[xs.len() - 1] <= 37.0);
        assert!(xs[0] < 33.01 && xs[xs.len() - 1] > 36.99);
    }
    // 4 m at 2 kHz and 13.9 m/s is 576 samples: drawn whole, every peak of the swing kept.
    assert!((max_y(&f.panels[0].lines[0]) - 0.12).abs() < 1e-3);
    // The zoom's y range fits the data (here 0.02‥0.31) rather than starting at 0 ...
    let (y0, y1) = f.panels[0].y_range;
    assert!(
        y0 == 0.0 && (y1 - (0.3137 + 0.4 * 0.2937)).abs() < 2e-3,
        "{y0} {y1}"
    );
    // ... so a small swing on a large mean fills the panel.
    let mut lifted = Synthetic::new();
    for w in [0, 1] {
        lifted.creep[w].iter_mut().for_each(|c| *c += 0.2);
    }
    // The two-point wheel's points carry nothing here, so only the wheels' lines set the
    // range.
    lifted.points[1] = [Vec::new(), Vec::new()];
    let (y0, y1) = zoom_figure(&lifted.series()).panels[1].y_range;
    assert!(y0 > 0.2 && y0 < 0.22 && y1 > 0.31, "{y0} {y1}");
    // A curve body shorter than the zoom is shown whole.
    s.curve_body_m[0] = (30.0, 32.0);
    assert_eq!(zoom_window_m(&s), (30.0, 32.0));
}

/// The markers sit at the sleeper-passing frequency and at the synthetic sines, and the
/// drawn spectrum peaks there with the sine's amplitude.
#[test]
fn spectrum_marks_sleeper_passing_and_the_dominant_peak() {
    let run = Synthetic::new();
    let f = spectrum_figure(&run.series());
    assert_eq!((f.stem, f.grid), ("spectrum", (1, 2)));
    assert_eq!(f.panels[0].x_range, (0.0, 5.0 * SLEEPER_HZ));
    for (panel, (hz, amplitude)) in f.panels.iter().zip([(HIGH_HZ, 0.05), (LOW_HZ, 0.03)]) {
        let [sleeper, peak] = panel.markers.as_slice() else {
            panic!("two markers expected: {:?}", panel.markers)
        };
        assert_eq!(sleeper.x, SLEEPER_HZ);
        assert_eq!(sleeper.label, "sleeper passing 20.3 Hz");
        assert!((peak.x - hz).abs() < 0.05, "{} vs {hz}", peak.x);
        assert_eq!(peak.tag, format!("{hz:.1} Hz"));
        let lambda = format!("λ = {:.2} m", SPEED_MPS / hz);
        assert!(peak.label.contains(&lambda), "{}", peak.label);
        let line = &panel.lines[0];
        let top = line
            .points
            .iter()
            .copied()
            .fold((0.0, 0.0), |a, p| if p.1 > a.1 { p } else { a });
        assert!((top.0 - hz).abs() < 0.3, "drawn peak at {} Hz", top.0);
        assert!(
            (top.1 / amplitude - 1.0).abs() < 0.02,
            "drawn amplitude {}",
            top.1
        );
    }
    assert!(f.panels[1].caption.contains("low rail: dominant 47.0 Hz"));
}

#[test]
fn a_wheel_without_oscillation_gets_no_peak_marker() {
    let mut run = Synthetic::new();
    run.creep[1] = run.distance_m.iter().map(|d| 0.2 + 1e-3 * d).collect();
    let s = run.series();
    assert_eq!(leading_dominant_hz(&s, Rail::High), None);
    let f = spectrum_figure(&s);
    assert_eq!(f.panels[0].markers.len(), 1, "only sleeper passing");
    assert!(
        f.panels[0].caption.contains("no peak above"),
        "{}",
        f.panels[0].caption
    );
}

#[test]
fn bad_series_are_typed_errors() {
    let mut run = Synthetic::new();
    run.creep[3].pop();
    assert!(matches!(
        build_figures(&run.series()),
        Err(PlotError::SeriesLength { ref series, .. }) if series == "creep_force_factor[3]"
    ));
    let mut run = Synthetic::new();
    run.saturation[5][10] = f64::NAN;
    assert!(matches!(
        build_figures(&run.series()),
        Err(PlotError::Sample { index: 10, .. })
    ));
    let mut run = Synthetic::new();
    run.distance_m[7] = run.distance_m[6];
    let e = build_figures(&run.series()).unwrap_err();
    assert!(e.to_string().contains("distance_m[7]"), "{e}");
    let mut run = Synthetic::new();
    run.curve_body_m[2] = (50.0, 40.0);
    assert!(matches!(
        build_figures(&run.series()),
        Err(PlotError::CurveBody { wheelset: 2, .. })
    ));
    run.curve_body_m[2] = (40.0, 50.0);
    run.curve_body_m[0] = (70.0, 90.0);
    let e = build_figures(&run.series()).unwrap_err();
    assert!(matches!(e, PlotError::CurveBody { wheelset: 0, .. }), "{e}");
    let run = Synthetic::new();
    let mut s = run.series();
    s.sample_hz = 0.0;
    assert!(matches!(
        build_figures(&s),
        Err(PlotError::Value {
            name: "sample_hz",
            ..
        })
    ));
    let mut s = run.series();
    s.dominant_band_hz = (50.0, 10.0);
    assert!(build_figures(&s).is_err());
    let mut s = run.series();
    s.distance_m = &run.distance_m[..3];
    assert!(matches!(
        build_figures(&s),
        Err(PlotError::TooFewSamples { len: 3, .. })
    ));
}

#[test]
fn an_unwritable_directory_is_a_write_error() {
    let dir = scratch_dir("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, b"x").unwrap();
    let run = Synthetic::new();
    let e = write_figures(&file.join("figures"), &run.series()).unwrap_err();
    assert!(matches!(e, PlotError::Write(_)), "{e}");
    let e = HostError::from(e);
    assert!(matches!(e, HostError::Write(_)), "{e}");
    assert_eq!(e.exit_code(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Removes a test's directory, unless `RAILSLIP_KEEP_TEST_FIGURES` is set (to look at the
/// figures).
fn clean_up(dir: &std::path::Path) {
    if std::env::var_os("RAILSLIP_KEEP_TEST_FIGURES").is_none() {
        std::fs::remove_dir_all(dir).unwrap();
    } else {
        eprintln!("figures kept in {}", dir.display());
    }
}

#[test]
fn writes_six_files() {
    let dir = scratch_dir("files");
    let run = Synthetic::new();
    let paths = write_figures(&dir, &run.series()).unwrap();
    let names: Vec<String> = paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "creep-force.svg",
            "creep-force.png",
            "creep-force-zoom.svg",
            "creep-force-zoom.png",
            "spectrum.svg",
            "spectrum.png"
        ]
    );
    for p in &paths {
        assert!(
            std::fs::metadata(p).unwrap().len() > 10_000,
            "{}",
            p.display()
        );
    }
    clean_up(&dir);
}

/// Every `<text>` of an SVG: (x, y, content).
fn svg_texts(svg: &str) -> Vec<(f64, f64, String)> {
    svg.split("<text ")
        .skip(1)
        .map(|t| {
            let (attributes, rest) = t.split_once('>').unwrap();
            let content = rest.split_once("</text>").unwrap().0.trim().to_string();
            (
                attribute(attributes, "x"),
                attribute(attributes, "y"),
                content,
            )
        })
        .collect()
}

fn attribute(attributes: &str, name: &str) -> f64 {
    let start = attributes
        .find(&format!(" {name}=\""))
        .map(|i| i + name.len() + 3);
    let start =
        start.unwrap_or_else(|| attributes.find(&format!("{name}=\"")).unwrap() + name.len() + 2);
    let end = start + attributes[start..].find('"').unwrap();
    attributes[start..end].parse().unwrap()
}

/// The x of the first point of every polyline drawn in `colour` (`#RRGGBB`).
fn polyline_xs(svg: &str, colour: &str) -> Vec<f64> {
    svg.split("<polyline ")
        .skip(1)
        .filter(|p| p.contains(&format!("stroke=\"{colour}\"")))
        .map(|p| {
            let points = p.split_once("points=\"").unwrap().1;
            points.split(',').next().unwrap().trim().parse().unwrap()
        })
        .collect()
}

/// The SVG names the scenario, the axes with units and the marked frequencies, and draws
/// the sleeper-passing and peak markers where the frequency axis puts 20.3 and 23.5 Hz.
#[test]
fn svg_spectrum_shows_the_markers_at_their_frequencies() {
    let run = Synthetic::new();
    let figures = build_figures(&run.series()).unwrap();
    let svg = files::render_svg(&figures[2]).unwrap();
    assert!(
        svg.starts_with("<svg width=\"1600\" height=\"700\""),
        "{}",
        &svg[..80]
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    let texts = svg_texts(&svg);
    let has = |s: &str| texts.iter().any(|t| t.2.contains(s));
    for s in [
        "synthetic-240m: spectrum of the leading wheelset",
        "frequency (Hz)",
        "amplitude of the creep force factor (–)",
        "sleeper passing 20.3 Hz",
        "dominant 23.5 Hz, λ = 0.59 m",
        "dominant 47.0 Hz, λ = 0.30 m",
        "(a) leading wheelset 1, high rail",
        "(b) leading wheelset 1, low rail",
    ] {
        assert!(has(s), "no text {s:?} in {texts:?}");
    }
    // The pixel scale of panel (a)'s frequency axis, from its tick labels.
    let tick_x = |label: &str| texts.iter().find(|t| t.2 == label).unwrap().0;
    let (x20, x40) = (tick_x("20.0"), tick_x("40.0"));
    let pixel = |hz: f64| x20 + (hz - 20.0) / 20.0 * (x40 - x20);
    let sleeper_x = polyline_xs(&svg, "#2CA02C")[0];
    assert!(
        (sleeper_x - pixel(SLEEPER_HZ)).abs() <= 1.0,
        "{sleeper_x} vs {}",
        pixel(SLEEPER_HZ)
    );
    let peak_x = polyline_xs(&svg, "#FF7F0E")[0];
    assert!(
        (peak_x - pixel(HIGH_HZ)).abs() <= 1.0,
        "{peak_x} vs {}",
        pixel(HIGH_HZ)
    );
}

#[test]
fn svg_distance_figure_labels_axes_and_panels() {
    let run = Synthetic::new();
    let figures = build_figures(&run.series()).unwrap();
    let texts = svg_texts(&files::render_svg(&figures[0]).unwrap());
    let count = |s: &str| texts.iter().filter(|t| t.2 == s).count();
    assert_eq!(
        count("synthetic-240m: creep force factor and saturation value"),
        1
    );
    assert_eq!(count("distance of the car body centre (m)"), 4);
    assert_eq!(count("force / static wheel load (–)"), 4);
    assert_eq!(count("creep force factor"), 4, "one legend entry per panel");
    assert_eq!(count("saturation value μs·N / static load"), 4);
    assert_eq!(count("zoom window"), 2, "on the leading wheelset's panels");
    assert_eq!(count("(c) trailing wheelset 2, high rail"), 1);
}

/// Decodes a PNG: its size and 8-bit RGB pixels.
fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut rgb = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut rgb).unwrap();
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgb, png::BitDepth::Eight)
    );
    rgb.truncate(info.buffer_size());
    (info.width, info.height, rgb)
}

/// The PNGs decode at the figure's size, their title is rasterised (dark pixels in the
/// title band: the shipped font works with no system font), and the spectrum's markers
/// and line are drawn in their colours.
#[test]
fn pngs_decode_with_text_and_markers() {
    let dir = scratch_dir("png");
    let run = Synthetic::new();
    let paths = write_figures(&dir, &run.series()).unwrap();
    let figures = build_figures(&run.series()).unwrap();
    for (figure, png_path) in figures.iter().zip(paths.iter().skip(1).step_by(2)) {
        let (width, height, rgb) = decode_png(&std::fs::read(png_path).unwrap());
        assert_eq!((width, height), figure.size_px, "{}", png_path.display());
        let pixel = |x: u32, y: u32| {
            let i = 3 * (y * width + x) as usize;
            [rgb[i], rgb[i + 1], rgb[i + 2]]
        };
        let dark_title_pixels = (0..45)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .filter(|&(x, y)| pixel(x, y).iter().all(|&c| c < 96))
            .count();
        assert!(
            dark_title_pixels > 500,
            "{}: {dark_title_pixels}",
            png_path.display()
        );
    }
    let (width, _, rgb) = decode_png(&std::fs::read(&paths[5]).unwrap());
    let count = |colour: [u8; 3]| rgb.chunks(3).filter(|p| *p == colour).count();
    assert!(
        count([0x2c, 0xa0, 0x2c]) > 400,
        "sleeper-passing marker drawn"
    );
    assert!(count([0xff, 0x7f, 0x0e]) > 400, "peak marker drawn");
    assert!(
        count([0x1f, 0x5f, 0xbf]) > width as usize,
        "spectrum line drawn"
    );
    clean_up(&dir);
}

proptest::proptest! {
    // NOTE: each case renders a PNG.
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(4))]

    /// Regression: with 2-pixel data lines, plotters' polygon outline of a min–max envelope
    /// (a jagged stick–slip trace) threw spikes across the whole PNG, far outside the panel.
    /// The title band and the bottom axis-label band must hold no pixel of a data colour,
    /// whatever the noise on the trace.
    #[test]
    fn jagged_lines_spiked_out_of_their_panels(
        noise in proptest::collection::vec(0.0..1.0_f64, 4096),
    ) {
        let mut run = Synthetic::new();
        // A stick–slip-like trace: a slow build-up, a sudden drop, and the noise.
        let len = run.distance_m.len();
        for w in 0..8 {
            run.creep[w] = (0..len)
                .map(|i| {
                    let n = noise[(w * len + i) % noise.len()];
                    0.1 + 0.2 * ((i % 97) as f64 / 97.0) + 0.1 * n
                })
                .collect();
            let creep = run.creep[w].clone();
            run.saturation[w] = creep
                .iter()
                .map(|c| c + 0.05 * (c * 1e3).sin().abs())
                .collect();
        }
        let figures = build_figures(&run.series()).unwrap();
        let (width, height, rgb) = decode_png(&files::render_png(&figures[0]).unwrap());
        let data = |p: &[u8]| p == [0x1f, 0x5f, 0xbf] || p == [0xd6, 0x27, 0x28];
        let stray = |rows: std::ops::Range<u32>| {
            rows.flat_map(|y| (0..width).map(move |x| 3 * (y * width + x) as usize))
                .filter(|&i| data(&rgb[i..i + 3]))
                .count()
        };
        proptest::prop_assert_eq!(stray(0..45), 0, "data pixels in the title band");
        proptest::prop_assert_eq!(
            stray(height - 25..height),
            0,
            "data pixels below the bottom axes"
        );
    }
}

/// A short run that ends before the trailing wheelsets leave the arc: their curve bodies
/// are shaded up to the last sample, and one wholly past the end gets no band.
#[test]
fn curve_bodies_past_the_end_are_clipped() {
    let mut run = Synthetic::new();
    let last = *run.distance_m.last().unwrap();
    run.curve_body_m[1] = (60.0, 90.0);
    let f = distance_figure(&run.series());
    let band = &f.panels[2].bands[0];
    assert_eq!((band.from, band.to), (60.0, last));
    assert_eq!(
        f.panels[0].bands[0].to, 50.0,
        "the leading wheelset's is whole"
    );
    run.curve_body_m[1] = (70.0, 90.0);
    let figures = build_figures(&run.series()).unwrap();
    assert!(figures[0].panels[2].bands.is_empty());
    assert!(figures[0].panels[3].bands.is_empty());
}
