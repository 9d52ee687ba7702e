//! Figures: line charts (the MRMR precision/recall curves, k-means separation measures)
//! and grouped bar charts (class distributions), drawn as SVG with plotters and rasterised
//! to PNG with resvg.

use std::sync::{Arc, OnceLock};

use plotters::prelude::*;

use super::ReportError;

const FONT: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(127, 127, 127),
];

/// One line of a [`LineChart`].
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Drawn dashed-looking (thin, grey-toned) as a reference line.
    pub reference: bool,
}

/// A line chart with a legend.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// Logarithmic x axis (k-means k from 2 to 1500).
    pub log_x: bool,
    /// Reverse the x axis (the MRMR curve goes from 32 features down to 1).
    pub reverse_x: bool,
}

/// A grouped bar chart: one group per category, one bar per series.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BarChart {
    pub title: String,
    pub y_label: String,
    pub categories: Vec<String>,
    pub series: Vec<(String, Vec<f64>)>,
}

const W: u32 = 800;
const H: u32 = 500;

fn fig_err(name: &str, e: impl std::fmt::Display) -> ReportError {
    ReportError::Figure {
        name: name.to_string(),
        detail: e.to_string(),
    }
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo, hi)
    }
}

impl LineChart {
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (W, H)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fig_err(&self.title, e))?;
            let (x0, x1) = bounds(
                self.series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
            );
            let (y0, y1) = self.y_range.unwrap_or_else(|| {
                let (a, b) = bounds(
                    self.series
                        .iter()
                        .flat_map(|s| s.points.iter().map(|p| p.1)),
                );
                let pad = (b - a) * 0.05;
                (a - pad, b + pad)
            });
            let tx = |x: f64| -> f64 {
                let v = if self.log_x { x.max(1e-9).log10() } else { x };
                if self.reverse_x {
                    -v
                } else {
                    v
                }
            };
            let (a, b) = (tx(x0), tx(x1));
            let (xa, xb) = if a <= b { (a, b) } else { (b, a) };
            let log_x = self.log_x;
            let reverse = self.reverse_x;
            let untx = move |v: f64| -> f64 {
                let v = if reverse { -v } else { v };
                if log_x {
                    10f64.powf(v)
                } else {
                    v
                }
            };
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 22))
                .margin(15)
                .x_label_area_size(45)
                .y_label_area_size(60)
                .build_cartesian_2d(xa..xb, y0..y1)
                .map_err(|e| fig_err(&self.title, e))?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .x_label_formatter(&|v| {
                    let x = untx(*v);
                    if x.abs() >= 100.0 || (x - x.round()).abs() < 1e-6 {
                        format!("{:.0}", x)
                    } else {
                        format!("{x:.2}")
                    }
                })
                .draw()
                .map_err(|e| fig_err(&self.title, e))?;
            // a reference line takes the colour of the data series of the same position,
            // lightened, so "telemeter, will_interact" pairs with "will_interact"
            let (mut data_i, mut ref_i) = (0, 0);
            for s in self.series.iter() {
                let color = if s.reference {
                    ref_i += 1;
                    PALETTE[(ref_i - 1) % 5].mix(0.45).to_rgba()
                } else {
                    data_i += 1;
                    PALETTE[(data_i - 1) % 5].to_rgba()
                };
                let style = ShapeStyle::from(&color).stroke_width(if s.reference { 3 } else { 2 });
                let pts: Vec<(f64, f64)> = s.points.iter().map(|&(x, y)| (tx(x), y)).collect();
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))
                    .map_err(|e| fig_err(&self.title, e))?
                    .label(s.name.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
                if !s.reference && pts.len() <= 60 {
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| fig_err(&self.title, e))?;
                }
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(SeriesLabelPosition::LowerRight)
                .draw()
                .map_err(|e| fig_err(&self.title, e))?;
            root.present().map_err(|e| fig_err(&self.title, e))?;
        }
        Ok(out)
    }
}

impl BarChart {
    pub fn to_svg(&self) -> Result<String, ReportError> {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (W, H)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fig_err(&self.title, e))?;
            let ymax = self
                .series
                .iter()
                .flat_map(|s| s.1.iter().copied())
                .fold(0.0f64, f64::max)
                .max(1e-9)
                * 1.15;
            let nc = self.categories.len().max(1);
            let ns = self.series.len().max(1);
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 22))
                .margin(15)
                .x_label_area_size(45)
                .y_label_area_size(60)
                .build_cartesian_2d(0f64..nc as f64, 0f64..ymax)
                .map_err(|e| fig_err(&self.title, e))?;
            let cats = self.categories.clone();
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(nc * 2 + 1)
                .x_label_formatter(&|v| {
                    let i = (*v - 0.5).round();
                    if (*v - 0.5 - i).abs() < 0.01 && i >= 0.0 {
                        cats.get(i as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                })
                .y_desc(&self.y_label)
                .draw()
                .map_err(|e| fig_err(&self.title, e))?;
            let width = 0.8 / ns as f64;
            for (si, (name, vals)) in self.series.iter().enumerate() {
                let color = PALETTE[si % 5];
                chart
                    .draw_series(vals.iter().enumerate().map(|(ci, &v)| {
                        let x = ci as f64 + 0.1 + si as f64 * width;
                        Rectangle::new([(x, 0.0), (x + width * 0.95, v)], color.filled())
                    }))
                    .map_err(|e| fig_err(&self.title, e))?
                    .label(name.clone())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 12, y + 5)], color.filled())
                    });
                for (ci, &v) in vals.iter().enumerate() {
                    let x = ci as f64 + 0.1 + si as f64 * width;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!("{v:.1}"),
                            (x, v + ymax * 0.02),
                            ("sans-serif", 13),
                        )))
                        .map_err(|e| fig_err(&self.title, e))?;
                }
            }
            if ns > 1 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| fig_err(&self.title, e))?;
            }
            root.present().map_err(|e| fig_err(&self.title, e))?;
        }
        Ok(out)
    }
}

fn fontdb() -> Arc<resvg::usvg::fontdb::Database> {
    static DB: OnceLock<Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_font_data(FONT.to_vec());
        db.set_sans_serif_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

/// Rasterises an SVG document to PNG bytes with the embedded font.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, ReportError> {
    let opt = resvg::usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: fontdb(),
        ..Default::default()
    };
    let tree = resvg::usvg::Tree::from_str(svg, &opt).map_err(|e| fig_err("svg", e))?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| fig_err("svg", "empty size"))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| fig_err("png", e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_chart_renders_to_svg_and_png() {
        let c = LineChart {
            title: "Precision vs features".into(),
            x_label: "features".into(),
            y_label: "precision".into(),
            series: vec![
                Series {
                    name: "all".into(),
                    points: (1..=32)
                        .map(|k| (k as f64, 0.5 + k as f64 / 100.0))
                        .collect(),
                    reference: false,
                },
                Series {
                    name: "telemeter".into(),
                    points: vec![(1.0, 0.6), (32.0, 0.6)],
                    reference: true,
                },
            ],
            y_range: Some((0.0, 1.0)),
            log_x: false,
            reverse_x: true,
        };
        let svg = c.to_svg().unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("telemeter"));
        let png = svg_to_png(&svg).unwrap();
        let img = image::load_from_memory(&png).unwrap();
        assert_eq!((img.width(), img.height()), (W, H));
        // text was drawn: some dark pixels exist in the title band
        let rgb = img.to_rgb8();
        let dark = (0..W)
            .flat_map(|x| (5..35).map(move |y| (x, y)))
            .filter(|&(x, y)| rgb.get_pixel(x, y)[0] < 100)
            .count();
        assert!(dark > 50, "title text rendered ({dark} dark pixels)");
    }

    #[test]
    fn bar_chart_renders() {
        let b = BarChart {
            title: "Frames per class".into(),
            y_label: "%".into(),
            categories: vec!["a".into(), "b".into()],
            series: vec![("5 classes".into(), vec![10.0, 90.0])],
        };
        let png = svg_to_png(&b.to_svg().unwrap()).unwrap();
        assert!(image::load_from_memory(&png).is_ok());
    }
}
