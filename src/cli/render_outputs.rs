//! Where `gimbal render` writes, and in what order.
//!
//! Every output is checked before anything is rendered (an [`OutputPlan`]:
//! no output over an input, no two outputs on one file, every folder there),
//! then opened (a temporary file beside each destination, a staging folder for
//! `--frames`), fed while the frames render, one frame at a time, and committed
//! only once every frame is done. A failure anywhere before the commit leaves
//! every file on disk as it was.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use tiny_skia::Pixmap;

use gimbal::encode::ApngStream;
use gimbal::encode::GifStream;
use gimbal::encode::{self, EncodeError};
use gimbal::encode::{SheetBuilder, SheetLayout};
use gimbal::output_plan::{FrameStage, OutputPlan, PendingFile};
use gimbal::raster::{Rendered, depth_image};

use super::render::RenderArgs;

/// The outputs `args` ask for, with `inputs` (what was read) that none may overwrite.
pub fn plan(args: &RenderArgs, inputs: &[PathBuf]) -> OutputPlan {
    let mut plan = OutputPlan::default();
    for (i, input) in inputs.iter().enumerate() {
        plan.input(if i == 0 { "the input" } else { "an input file" }, input);
    }
    let files = [
        ("-o", &args.output),
        ("--depth-out", &args.depth_out),
        ("--gif", &args.gif),
        ("--apng", &args.apng),
        ("--sheet", &args.sheet),
    ];
    for (flag, path) in files {
        if let Some(path) = path {
            plan.output(flag, path);
        }
    }
    if let Some(dir) = &args.frames {
        plan.frames("--frames", dir);
    }
    plan
}

/// The open outputs of one render; dropped without [`Outputs::commit`], they
/// leave nothing behind.
#[derive(Default)]
pub struct Outputs {
    png: Option<PendingFile>,
    depth: Option<PendingFile>,
    gif: Option<PendingFile>,
    apng: Option<PendingFile>,
    sheet: Option<PendingFile>,
    frames: Option<FrameStage>,
}

fn open(path: &Option<PathBuf>) -> anyhow::Result<Option<PendingFile>> {
    Ok(path.as_deref().map(PendingFile::create).transpose()?)
}

impl Outputs {
    /// Checks `plan` and opens every output `args` name.
    pub fn open(args: &RenderArgs, plan: &OutputPlan) -> anyhow::Result<Outputs> {
        plan.check()?;
        Ok(Outputs {
            png: open(&args.output)?,
            depth: open(&args.depth_out)?,
            gif: open(&args.gif)?,
            apng: open(&args.apng)?,
            sheet: open(&args.sheet)?,
            frames: args.frames.as_deref().map(FrameStage::create).transpose()?,
        })
    }

    /// Whether an output takes every frame (not only the first).
    pub fn wants_every_frame(args: &RenderArgs) -> bool {
        args.frames.is_some() || args.gif.is_some() || args.apng.is_some() || args.sheet.is_some()
    }

    /// Writes `-o` and `--depth-out` from one rendered frame.
    pub fn write_still(&mut self, rendered: &Rendered) -> anyhow::Result<()> {
        if let Some(file) = &mut self.png {
            write_bytes(file, &png_bytes(&rendered.color)?)?;
        }
        if let Some(file) = &mut self.depth {
            let bytes = depth_image::encode_png(&rendered.depth).context("encoding the depth image")?;
            write_bytes(file, &bytes)?;
        }
        Ok(())
    }

    /// Streams each of `frames` (index, rendered) into every output as it comes,
    /// then finishes the animations. `-o` and `--depth-out` take the first frame.
    pub fn write_animation<E>(
        &mut self,
        frames: impl ExactSizeIterator<Item = (u32, Result<Rendered, E>)>,
        fps: f32,
        mut progress: impl FnMut(),
    ) -> anyhow::Result<()>
    where
        anyhow::Error: From<E>,
    {
        let count = frames.len() as u32;
        let mut frames = frames.peekable();
        let Some((_, Ok(first))) = frames.peek() else {
            return match frames.next() {
                Some((_, Err(error))) => Err(error.into()),
                _ => Ok(()),
            };
        };
        let (width, height) = (first.color.width(), first.color.height());
        self.write_still(first)?;
        let layout = self.sheet.as_ref().map(|_| SheetLayout::new(count, width, height, 0)).transpose()?;
        let mut sheet = layout.map(|layout| SheetBuilder::new(layout, width, height)).transpose()?;
        let mut gif = self.gif.as_mut().map(|f| GifStream::new(f, width, height, fps)).transpose()?;
        let mut apng =
            self.apng.as_mut().map(|f| ApngStream::new(f, width, height, count, fps)).transpose()?;
        for (index, rendered) in frames {
            let rendered = rendered?;
            let color = &rendered.color;
            if let Some(stage) = &mut self.frames {
                let name = encode::frame_path(Path::new(""), index);
                stage.write(&name.to_string_lossy(), &png_bytes(color)?)?;
            }
            if let Some(gif) = &mut gif {
                gif.add(color).with_context(|| format!("--gif at frame {index}"))?;
            }
            if let Some(apng) = &mut apng {
                apng.add(color).with_context(|| format!("--apng at frame {index}"))?;
            }
            if let Some(sheet) = &mut sheet {
                sheet.add(color, index)?;
            }
            progress();
        }
        // Dropping the GIF stream writes its trailer.
        drop(gif);
        if let Some(apng) = apng {
            apng.finish().context("--apng")?;
        }
        if let (Some(sheet), Some(file)) = (sheet, &mut self.sheet) {
            encode::write_png_consuming(sheet.finish(), file).context("--sheet")?;
        }
        Ok(())
    }

    /// Moves every output into place; returns how many frames `--frames` wrote.
    pub fn commit(self) -> anyhow::Result<Option<(PathBuf, usize)>> {
        for file in [self.png, self.depth, self.gif, self.apng, self.sheet].into_iter().flatten() {
            file.commit()?;
        }
        match self.frames {
            Some(stage) => {
                let dir = stage.dir().to_path_buf();
                let written = stage.commit()?;
                Ok(Some((dir, written.len())))
            }
            None => Ok(None),
        }
    }
}

fn png_bytes(pixmap: &Pixmap) -> Result<Vec<u8>, EncodeError> {
    pixmap.encode_png().map_err(|e| EncodeError::Format { format: "PNG", message: e.to_string() })
}

fn write_bytes(file: &mut PendingFile, bytes: &[u8]) -> anyhow::Result<()> {
    file.write_all(bytes).with_context(|| format!("cannot write {}", file.path().display()))
}
