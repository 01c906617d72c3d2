//! Line charts written as SVG and PNG: a [`Figure`] is a grid of [`Panel`]s, each with one or
//! more overlaid [`Series`] (a legend appears when there are several).
//!
//! Plain data in, files out: the module knows nothing of trajectories. Each series has its own
//! x values, so a panel can plot against time or be an x-y projection of a tool path. All text
//! is measured and rasterised with a font embedded in the binary (see [`font`]), so plotting
//! works on a machine with no system fonts. Input is validated before anything is drawn: an
//! empty or non-finite series is a [`PlotError`] naming the panel and the series.

mod axis_range;
mod font;
mod render;

use plotters::prelude::{BitMapBackend, IntoDrawingArea, SVGBackend};
use std::borrow::Cow;
use std::fmt;
use std::path::{Path, PathBuf};

pub use render::figure_size;

/// One line: the points `(x[i], y[i])` joined in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Series<'a> {
    /// Legend text (shown when the panel has several series).
    pub label: String,
    /// Abscissae, e.g. time in s, or tool x in m for an x-y projection.
    pub x: Cow<'a, [f64]>,
    /// Ordinates, same length as `x`.
    pub y: Cow<'a, [f64]>,
}

impl<'a> Series<'a> {
    /// A series from borrowed or owned values (`&t`, `&t[..]`, or a `Vec<f64>` for each axis).
    pub fn new(
        label: impl Into<String>,
        x: impl Into<Cow<'a, [f64]>>,
        y: impl Into<Cow<'a, [f64]>>,
    ) -> Self {
        Self {
            label: label.into(),
            x: x.into(),
            y: y.into(),
        }
    }
}

/// One chart: axes, labels with units, and overlaid series in distinct colours.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel<'a> {
    /// Caption above the chart.
    pub title: String,
    /// x axis label, with its unit, e.g. `"time t [s]"`.
    pub x_label: String,
    /// y axis label, with its unit, e.g. `"jerk [rad/s³]"`.
    pub y_label: String,
    /// The lines, drawn in order; at least one.
    pub series: Vec<Series<'a>>,
}

/// Panels laid out row by row in a grid of `columns` columns under a title.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure<'a> {
    /// Text across the top of the figure.
    pub title: String,
    /// Grid columns (at least 1): 2 for a 2 x 2 grid of four panels, 1 for a stack.
    pub columns: usize,
    /// The panels; at least one.
    pub panels: Vec<Panel<'a>>,
}

/// Which coordinate of a series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Abscissa.
    X,
    /// Ordinate.
    Y,
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
        })
    }
}

/// An output file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics (RGB, 8 bits per channel).
    Png,
}

impl fmt::Display for ImageFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ImageFormat::Svg => "SVG",
            ImageFormat::Png => "PNG",
        })
    }
}

/// Why a figure could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The figure has no panels.
    #[error("figure {figure:?} has no panels")]
    NoPanels {
        /// Figure title.
        figure: String,
    },
    /// `columns` is zero.
    #[error("figure {figure:?} has 0 columns; at least 1 is needed")]
    ZeroColumns {
        /// Figure title.
        figure: String,
    },
    /// A panel has no series.
    #[error("panel {panel:?} has no series")]
    NoSeries {
        /// Panel title.
        panel: String,
    },
    /// A series has no points.
    #[error("series {series:?} in panel {panel:?} has no points")]
    EmptySeries {
        /// Panel title.
        panel: String,
        /// Series label.
        series: String,
    },
    /// A series has different numbers of x and y values.
    #[error("series {series:?} in panel {panel:?} has {x_len} x values but {y_len} y values")]
    LengthMismatch {
        /// Panel title.
        panel: String,
        /// Series label.
        series: String,
        /// Number of x values.
        x_len: usize,
        /// Number of y values.
        y_len: usize,
    },
    /// A NaN or infinite value.
    #[error("series {series:?} in panel {panel:?}: {axis}[{index}] = {value} is not finite")]
    NonFinite {
        /// Panel title.
        panel: String,
        /// Series label.
        series: String,
        /// Which coordinate.
        axis: Axis,
        /// Index of the first non-finite value.
        index: usize,
        /// The value (NaN or ±inf).
        value: f64,
    },
    /// A finite value too large to draw (its axis span would overflow `f64`).
    #[error(
        "series {series:?} in panel {panel:?}: {axis}[{index}] = {value:e} exceeds the plottable \
         magnitude {limit:e}"
    )]
    TooLarge {
        /// Panel title.
        panel: String,
        /// Series label.
        series: String,
        /// Which coordinate.
        axis: Axis,
        /// Index of the first such value.
        index: usize,
        /// The value.
        value: f64,
        /// [`MAX_MAGNITUDE`].
        limit: f64,
    },
    /// The embedded font's bytes did not parse (a packaging bug).
    #[error("the embedded DejaVu Sans font could not be loaded")]
    EmbeddedFont,
    /// plotters failed while drawing (e.g. a glyph could not be laid out).
    #[error("drawing the {format} for {path}: {source}")]
    Render {
        /// Which output.
        format: ImageFormat,
        /// The file it was for.
        path: PathBuf,
        /// plotters' error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// The PNG encoder failed.
    #[error("encoding the PNG {path}: {source}")]
    PngEncode {
        /// The file it was for.
        path: PathBuf,
        /// The encoder's error.
        source: png::EncodingError,
    },
    /// Creating the output directory or writing a file failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
}

/// Largest magnitude a plotted value may have: far beyond any physical quantity, and small
/// enough that axis spans and margins stay finite.
pub const MAX_MAGNITUDE: f64 = 1e300;

/// Smallest and largest x and y over all series of one panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DataBounds {
    /// Smallest x.
    pub x_min: f64,
    /// Largest x.
    pub x_max: f64,
    /// Smallest y.
    pub y_min: f64,
    /// Largest y.
    pub y_max: f64,
}

/// Checks `figure` (at least one panel and one column, every panel with a series, every series
/// non-empty, equal lengths, finite values of magnitude at most [`MAX_MAGNITUDE`]) and returns
/// each panel's data bounds.
pub fn validate(figure: &Figure) -> Result<Vec<DataBounds>, PlotError> {
    if figure.panels.is_empty() {
        return Err(PlotError::NoPanels {
            figure: figure.title.clone(),
        });
    }
    if figure.columns == 0 {
        return Err(PlotError::ZeroColumns {
            figure: figure.title.clone(),
        });
    }
    figure.panels.iter().map(panel_bounds).collect()
}

fn panel_bounds(panel: &Panel) -> Result<DataBounds, PlotError> {
    if panel.series.is_empty() {
        return Err(PlotError::NoSeries {
            panel: panel.title.clone(),
        });
    }
    let mut bounds = DataBounds {
        x_min: f64::INFINITY,
        x_max: f64::NEG_INFINITY,
        y_min: f64::INFINITY,
        y_max: f64::NEG_INFINITY,
    };
    for series in &panel.series {
        let named = |series: &Series| (panel.title.clone(), series.label.clone());
        if series.x.len() != series.y.len() {
            let (panel, series_label) = named(series);
            return Err(PlotError::LengthMismatch {
                panel,
                series: series_label,
                x_len: series.x.len(),
                y_len: series.y.len(),
            });
        }
        if series.x.is_empty() {
            let (panel, series) = named(series);
            return Err(PlotError::EmptySeries { panel, series });
        }
        for (axis, values) in [(Axis::X, &series.x), (Axis::Y, &series.y)] {
            if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                let (panel, series) = named(series);
                return Err(PlotError::NonFinite {
                    panel,
                    series,
                    axis,
                    index,
                    value,
                });
            }
            if let Some((index, &value)) = values
                .iter()
                .enumerate()
                .find(|(_, v)| v.abs() > MAX_MAGNITUDE)
            {
                let (panel, series) = named(series);
                return Err(PlotError::TooLarge {
                    panel,
                    series,
                    axis,
                    index,
                    value,
                    limit: MAX_MAGNITUDE,
                });
            }
        }
        for (&x, &y) in series.x.iter().zip(series.y.iter()) {
            bounds.x_min = bounds.x_min.min(x);
            bounds.x_max = bounds.x_max.max(x);
            bounds.y_min = bounds.y_min.min(y);
            bounds.y_max = bounds.y_max.max(y);
        }
    }
    Ok(bounds)
}

/// `stem` with `.ext` appended (not replacing a dot already in the file name: `fig.v2` gives
/// `fig.v2.svg`).
fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

/// Writes `figure` to `stem.svg` and `stem.png` (creating the parent directory if needed) and
/// returns the two paths, SVG first. Both images are [`figure_size`] pixels (1600 x 1000 for a
/// 2 x 2 grid). Nothing is written if the figure is invalid (see [`validate`]).
pub fn write_figure(figure: &Figure, stem: &Path) -> Result<(PathBuf, PathBuf), PlotError> {
    let bounds = validate(figure)?;
    if !font::register_embedded_font() {
        return Err(PlotError::EmbeddedFont);
    }
    let size = figure_size(figure.panels.len(), figure.columns);
    let svg_path = with_suffix(stem, "svg");
    let png_path = with_suffix(stem, "png");

    let svg = render_svg(figure, &bounds, size, &svg_path)?;
    let png = render_png(figure, &bounds, size, &png_path)?;

    if let Some(dir) = stem.parent().filter(|dir| !dir.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    for (path, bytes) in [(&svg_path, svg.as_bytes()), (&png_path, png.as_slice())] {
        crate::output::atomic::replace_file(path, bytes).map_err(|source| PlotError::Io {
            path: path.clone(),
            source,
        })?;
    }
    Ok((svg_path, png_path))
}

fn render_error<E: std::error::Error + Send + Sync + 'static>(
    format: ImageFormat,
    path: &Path,
) -> impl FnOnce(E) -> PlotError + '_ {
    move |error| PlotError::Render {
        format,
        path: path.to_path_buf(),
        source: Box::new(error),
    }
}

fn render_svg(
    figure: &Figure,
    bounds: &[DataBounds],
    size: (u32, u32),
    path: &Path,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        render::draw_figure(&root, figure, bounds).map_err(render_error(ImageFormat::Svg, path))?;
        root.present()
            .map_err(render_error(ImageFormat::Svg, path))?;
    }
    Ok(svg)
}

fn render_png(
    figure: &Figure,
    bounds: &[DataBounds],
    (width, height): (u32, u32),
    path: &Path,
) -> Result<Vec<u8>, PlotError> {
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        render::draw_figure(&root, figure, bounds).map_err(render_error(ImageFormat::Png, path))?;
        root.present()
            .map_err(render_error(ImageFormat::Png, path))?;
    }
    let encode_error = |source| PlotError::PngEncode {
        path: path.to_path_buf(),
        source,
    };
    let mut png_bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut png_bytes, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(encode_error)?;
        writer.write_image_data(&rgb).map_err(encode_error)?;
        writer.finish().map_err(encode_error)?;
    }
    Ok(png_bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fs::File;

    /// A fresh directory under the system temp dir, unique to this process and test.
    fn test_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("geotraj-plot-test-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Width, height and RGB pixels of a PNG file, decoded.
    fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
        let decoder = png::Decoder::new(File::open(path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut pixels = vec![0; reader.output_buffer_size()];
        let frame = reader.next_frame(&mut pixels).unwrap();
        assert_eq!(frame.color_type, png::ColorType::Rgb);
        pixels.truncate(frame.buffer_size());
        (frame.width, frame.height, pixels)
    }

    /// Pixels in rows `rows` of an RGB image of `width` whose channels are all below 128.
    fn dark_pixels(pixels: &[u8], width: u32, rows: std::ops::Range<u32>) -> usize {
        let row_bytes = width as usize * 3;
        pixels[rows.start as usize * row_bytes..rows.end as usize * row_bytes]
            .chunks_exact(3)
            .filter(|p| p.iter().all(|&c| c < 128))
            .count()
    }

    /// The trimmed contents of the SVG's `<text>` elements.
    fn svg_texts(svg: &str) -> Vec<&str> {
        svg.split("<text")
            .skip(1)
            .filter_map(|element| {
                let body = &element[element.find('>')? + 1..];
                Some(body[..body.find("</text>")?].trim())
            })
            .collect()
    }

    fn time(n: usize, end: f64) -> Vec<f64> {
        (0..n).map(|i| end * i as f64 / (n - 1) as f64).collect()
    }

    /// Four panels in the shapes the CLI will plot: positions (overlay of joints), a constant
    /// (zero) acceleration, jerk at 1e-9 scale with two methods overlaid, an x-y tool path.
    fn sample_figure(t: &[f64]) -> Figure<'_> {
        let q1: Vec<f64> = t.iter().map(|&s| (2.0 * s).sin()).collect();
        let q2: Vec<f64> = t.iter().map(|&s| 0.5 * s * s - 1.0).collect();
        let jerk_geodesic: Vec<f64> = t.iter().map(|&s| 2e-9 * (3.0 * s).cos()).collect();
        let jerk_quintic: Vec<f64> = t.iter().map(|&s| 1e-9 * (s - 1.0)).collect();
        let path_x: Vec<f64> = t.iter().map(|&s| 0.4 + 0.1 * (3.0 * s).cos()).collect();
        let path_y: Vec<f64> = t.iter().map(|&s| 0.1 * (3.0 * s).sin()).collect();
        Figure {
            title: "Geodesic trajectory PUMA 560".into(),
            columns: 2,
            panels: vec![
                Panel {
                    title: "Joint positions".into(),
                    x_label: "time t [s]".into(),
                    y_label: "joint angle q [rad]".into(),
                    series: vec![Series::new("q1", t, q1), Series::new("q2", t, q2)],
                },
                Panel {
                    title: "Tool acceleration".into(),
                    x_label: "time t [s]".into(),
                    y_label: "acceleration [m/s²]".into(),
                    series: vec![Series::new("a", t, vec![0.0; t.len()])],
                },
                Panel {
                    title: "Jerk".into(),
                    x_label: "time t [s]".into(),
                    y_label: "jerk [rad/s³]".into(),
                    series: vec![
                        Series::new("geodesic", t, jerk_geodesic),
                        Series::new("joint-space quintic", t, jerk_quintic),
                    ],
                },
                Panel {
                    title: "Tool path (x-y projection)".into(),
                    x_label: "tool x [m]".into(),
                    y_label: "tool y [m]".into(),
                    series: vec![Series::new("tool", path_x, path_y)],
                },
            ],
        }
    }

    #[test]
    fn writes_svg_and_png_of_a_two_by_two_grid() {
        let dir = test_dir("grid");
        let t = time(200, 2.0);
        let figure = sample_figure(&t);
        let (svg_path, png_path) = write_figure(&figure, &dir.join("figure")).unwrap();
        assert_eq!(svg_path, dir.join("figure.svg"));
        assert_eq!(png_path, dir.join("figure.png"));

        let svg = std::fs::read_to_string(&svg_path).unwrap();
        let texts = svg_texts(&svg);
        assert!(svg.starts_with("<svg"), "{}", &svg[..40.min(svg.len())]);
        assert!(svg.contains("width=\"1600\"") && svg.contains("height=\"1000\""));
        for text in [
            "Geodesic trajectory PUMA 560",
            "Joint positions",
            "time t [s]",
            "joint angle q [rad]",
            "acceleration [m/s²]",
            "jerk [rad/s³]",
            "tool x [m]",
            "tool y [m]",
            // Legends of the overlaid panels; single-series panels have none.
            "q1",
            "geodesic",
            "joint-space quintic",
        ] {
            assert!(texts.contains(&text), "SVG lacks text {text:?}: {texts:?}");
        }
        assert!(
            !texts.contains(&"tool"),
            "single-series panel drew a legend"
        );
        // Jerk ticks are scientific; the constant-zero acceleration ticks are fixed-point.
        assert!(
            texts.contains(&"-2e-9") && texts.contains(&"1e-9"),
            "no scientific tick labels: {texts:?}"
        );
        assert!(texts.contains(&"0.0"), "no fixed tick label 0.0: {texts:?}");
        // Distinct colours for the overlaid series.
        assert!(
            svg.contains("#1F77B4") && svg.contains("#FF7F0E"),
            "palette colours"
        );

        let (width, height, pixels) = read_png(&png_path);
        assert_eq!((width, height), (1600, 1000));
        // The title band holds rasterised glyphs: black pixels exist only if text was drawn.
        let title_ink = dark_pixels(&pixels, width, 0..render::TITLE_HEIGHT);
        assert!(title_ink > 200, "title band has {title_ink} dark pixels");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn png_signature_and_header_give_the_size() {
        let dir = test_dir("header");
        let t = time(20, 1.0);
        let figure = Figure {
            title: "one panel".into(),
            columns: 1,
            panels: vec![Panel {
                title: "line".into(),
                x_label: "t [s]".into(),
                y_label: "y [m]".into(),
                series: vec![Series::new("y", &t, &t)],
            }],
        };
        let (_, png_path) = write_figure(&figure, &dir.join("one.v2")).unwrap();
        assert_eq!(png_path, dir.join("one.v2.png"));
        let bytes = std::fs::read(&png_path).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&bytes[12..16], b"IHDR");
        let width = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!((width, height), figure_size(1, 1));
        assert_eq!((width, height), (1000, 525));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn figure_sizes() {
        assert_eq!(figure_size(4, 2), (1600, 1000));
        assert_eq!(figure_size(3, 2), (1600, 1000));
        assert_eq!(figure_size(3, 1), (1000, 50 + 3 * 475));
        // More columns than panels: the grid shrinks to the panels.
        assert_eq!(figure_size(1, 3), (1000, 525));
    }

    #[test]
    fn constant_series_plots_centred() {
        let dir = test_dir("constant");
        let t = time(50, 1.0);
        for value in [0.0, 2.5, -3e-9] {
            let figure = Figure {
                title: format!("constant {value}"),
                columns: 1,
                panels: vec![Panel {
                    title: "flat".into(),
                    x_label: "t [s]".into(),
                    y_label: "a [m/s²]".into(),
                    series: vec![Series::new("a", &t, vec![value; t.len()])],
                }],
            };
            let (svg_path, png_path) = write_figure(&figure, &dir.join("flat")).unwrap();
            let svg = std::fs::read_to_string(&svg_path).unwrap();
            assert!(svg_texts(&svg).contains(&"a [m/s²]"));
            // The line is the series colour; it lies in the middle rows of the plot area.
            let (width, height, pixels) = read_png(&png_path);
            let row_has_line = |row: u32| {
                let start = (row * width * 3) as usize;
                pixels[start..start + (width * 3) as usize]
                    .chunks_exact(3)
                    .filter(|p| p == &[0x1f, 0x77, 0xb4])
                    .count()
                    > 500
            };
            let line_rows: Vec<u32> = (0..height).filter(|&r| row_has_line(r)).collect();
            assert!(!line_rows.is_empty(), "constant {value}: no line drawn");
            let mid = line_rows[line_rows.len() / 2];
            assert!(
                (200..330).contains(&mid),
                "constant {value}: line at row {mid} of {height}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn non_finite_values_name_the_series() {
        let t = time(10, 1.0);
        let mut y = vec![1.0; 10];
        y[3] = f64::NAN;
        let good = Series::new("good", &t, vec![0.0; 10]);
        let figure = Figure {
            title: "bad".into(),
            columns: 2,
            panels: vec![Panel {
                title: "velocities".into(),
                x_label: "t [s]".into(),
                y_label: "v [m/s]".into(),
                series: vec![good.clone(), Series::new("q3 velocity", &t, y)],
            }],
        };
        let dir = test_dir("nan");
        let stem = dir.join("nan");
        match write_figure(&figure, &stem) {
            Err(PlotError::NonFinite {
                panel,
                series,
                axis,
                index,
                value,
            }) => {
                assert_eq!(panel, "velocities");
                assert_eq!(series, "q3 velocity");
                assert_eq!((axis, index), (Axis::Y, 3));
                assert!(value.is_nan());
            }
            other => panic!("expected NonFinite, got {other:?}"),
        }
        assert!(!with_suffix(&stem, "svg").exists() && !with_suffix(&stem, "png").exists());

        let mut x = t.clone();
        x[9] = f64::INFINITY;
        let figure = Figure {
            panels: vec![Panel {
                series: vec![good, Series::new("inf", x, vec![0.0; 10])],
                ..figure.panels[0].clone()
            }],
            ..figure
        };
        let error = validate(&figure).unwrap_err();
        assert!(
            matches!(&error, PlotError::NonFinite { series, axis: Axis::X, index: 9, value, .. }
                if series == "inf" && *value == f64::INFINITY),
            "{error:?}"
        );
        assert_eq!(
            error.to_string(),
            "series \"inf\" in panel \"velocities\": x[9] = inf is not finite"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn structural_errors() {
        let t = time(5, 1.0);
        let panel = |series: Vec<Series<'static>>| Panel {
            title: "p".into(),
            x_label: "t [s]".into(),
            y_label: "y [1]".into(),
            series,
        };
        let figure = |columns, panels| Figure {
            title: "f".into(),
            columns,
            panels,
        };
        let ok = || Series::new("s", t.clone(), t.clone());
        assert!(validate(&figure(1, vec![panel(vec![ok()])])).is_ok());
        assert!(matches!(
            validate(&figure(1, vec![])),
            Err(PlotError::NoPanels { figure }) if figure == "f"
        ));
        assert!(matches!(
            validate(&figure(0, vec![panel(vec![ok()])])),
            Err(PlotError::ZeroColumns { .. })
        ));
        assert!(matches!(
            validate(&figure(1, vec![panel(vec![])])),
            Err(PlotError::NoSeries { panel }) if panel == "p"
        ));
        let empty = Series::new("empty one", Vec::new(), Vec::new());
        assert!(matches!(
            validate(&figure(1, vec![panel(vec![ok(), empty])])),
            Err(PlotError::EmptySeries { series, .. }) if series == "empty one"
        ));
        let short = Series::new("short", t.clone(), vec![1.0; 4]);
        assert!(matches!(
            validate(&figure(1, vec![panel(vec![short])])),
            Err(PlotError::LengthMismatch { series, x_len: 5, y_len: 4, .. }) if series == "short"
        ));
    }

    #[test]
    fn huge_values_are_rejected_extreme_ranges_plot() {
        let dir = test_dir("extreme");
        let t = vec![0.0, 1.0];
        let figure = |y: Vec<f64>| Figure {
            title: "extreme".into(),
            columns: 1,
            panels: vec![Panel {
                title: "p".into(),
                x_label: "t [s]".into(),
                y_label: "y [1]".into(),
                series: vec![Series::new("huge", t.clone(), y)],
            }],
        };
        let error = write_figure(&figure(vec![-1e308, 1e308]), &dir.join("e")).unwrap_err();
        assert!(
            matches!(&error, PlotError::TooLarge { series, axis: Axis::Y, index: 0, value, .. }
                if series == "huge" && *value == -1e308),
            "{error:?}"
        );
        // At the limit, around 1e15 with a unit span, and near the smallest subnormals: drawn.
        for y in [
            vec![-1e300, 1e300],
            vec![1e15, 1e15 + 1.0],
            vec![5e-324, 1e-323],
        ] {
            let (_, png) = write_figure(&figure(y.clone()), &dir.join("e")).unwrap();
            assert_eq!(read_png(&png).0, 1000, "{y:?}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bounds_span_all_series_of_a_panel() {
        let figure = Figure {
            title: "f".into(),
            columns: 1,
            panels: vec![Panel {
                title: "p".into(),
                x_label: "x [m]".into(),
                y_label: "y [m]".into(),
                series: vec![
                    Series::new("a", vec![0.0, 1.0], vec![-1.0, 2.0]),
                    Series::new("b", vec![-3.0, 0.5], vec![5.0, 0.0]),
                ],
            }],
        };
        let bounds = validate(&figure).unwrap();
        assert_eq!(
            bounds,
            vec![DataBounds {
                x_min: -3.0,
                x_max: 1.0,
                y_min: -1.0,
                y_max: 5.0
            }]
        );
    }

    #[test]
    fn io_error_names_the_path() {
        let dir = test_dir("io");
        let blocker = dir.join("not-a-dir");
        std::fs::write(&blocker, b"file").unwrap();
        let t = time(5, 1.0);
        let figure = Figure {
            title: "f".into(),
            columns: 1,
            panels: vec![Panel {
                title: "p".into(),
                x_label: "t [s]".into(),
                y_label: "y [m]".into(),
                series: vec![Series::new("s", &t, &t)],
            }],
        };
        let error = write_figure(&figure, &blocker.join("figure")).unwrap_err();
        match &error {
            PlotError::Io { path, .. } => assert_eq!(path, &blocker),
            other => panic!("expected Io, got {other:?}"),
        }
        assert!(error.to_string().contains("not-a-dir"), "{error}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
