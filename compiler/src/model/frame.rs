//! Named frames: every link of the model file, fixed to one body of the model, and the axes a
//! frame's Jacobian, velocity and acceleration are expressed in (Pinocchio's `Frame` and
//! `ReferenceFrame`).
//!
//! A URDF gives one frame per link below the base: a link on a moving joint is its body's
//! frame; one reached through fixed joints (or joints left locked by `--tip`) keeps its
//! placement on the body it was merged into, as Pinocchio keeps `FIXED_JOINT` frames. A DH
//! model gives `base`, each link's DH frame (frame `i` of the table: standard DH at the end
//! of link `i`, modified DH at its joint) and `tool`.

use super::{Pose, Robot};

/// A named frame fixed to one body.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The link's name as the model file writes it.
    pub name: String,
    /// The body it is fixed to: an index into [`Robot::joints`], or `None` for frame 0 (the
    /// base link: fixed at [`Robot::base`] in the world, or a floating base's own body).
    pub body: Option<usize>,
    /// The body's frame → this frame.
    pub placement: Pose,
    /// The frame this one hangs from in the model file's tree (an index into
    /// [`Robot::frames`], smaller than this frame's own); `None` for the base link's.
    pub parent: Option<usize>,
}

/// The axes (and the point) a frame's Jacobian, velocity and acceleration are expressed in:
/// Pinocchio's `ReferenceFrame`, with its meanings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Reference {
    /// The frame's own axes, at its origin (the body twist).
    Local,
    /// The world's axes, at the world's origin (the spatial twist: the velocity of the
    /// body point passing through the world's origin).
    World,
    /// The world's axes, at the frame's origin: the linear part is the origin's velocity
    /// in the world (what `jacobian0` gives of the tool).
    LocalWorldAligned,
}

impl Reference {
    /// The three, in the order generated code and the engines list them.
    pub const ALL: [Reference; 3] =
        [Reference::Local, Reference::World, Reference::LocalWorldAligned];

    /// `local`, `world`, `local_world_aligned` (the suffix of a frame's helpers).
    pub fn name(self) -> &'static str {
        match self {
            Reference::Local => "local",
            Reference::World => "world",
            Reference::LocalWorldAligned => "local_world_aligned",
        }
    }

    /// The variant's name in Rust (`LocalWorldAligned`).
    pub fn variant(self) -> &'static str {
        match self {
            Reference::Local => "Local",
            Reference::World => "World",
            Reference::LocalWorldAligned => "LocalWorldAligned",
        }
    }

    /// Its position in [`Reference::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Which frames get generated functions (`symdyn build --frames`, the derive's `frames`).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum FrameSelection {
    /// Every tip: the frames no other frame hangs from ([`Robot::tip_frames`]).
    #[default]
    Tips,
    /// Every frame of the model.
    All,
    /// These, by name (the model file's, or the identifier generated code spells).
    Named(Vec<String>),
}

/// A frame name the model does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the model has no frame {name:?}; its frames are: {known}")]
pub struct UnknownFrame {
    /// The name asked for.
    pub name: String,
    /// The model's frame names, comma-separated.
    pub known: String,
}

impl FrameSelection {
    /// `all`, `tips`, or comma-separated names.
    pub fn parse(text: &str) -> FrameSelection {
        match text.trim() {
            "all" => FrameSelection::All,
            "tips" => FrameSelection::Tips,
            names => FrameSelection::Named(
                names.split(',').map(|n| n.trim().to_string()).filter(|n| !n.is_empty()).collect(),
            ),
        }
    }

    /// The selected frames of `robot`, as indices into [`Robot::frames`], each once, in the
    /// model's order.
    pub fn resolve(&self, robot: &Robot) -> Result<Vec<usize>, UnknownFrame> {
        let mut chosen = match self {
            FrameSelection::Tips => robot.tip_frames(),
            FrameSelection::All => (0..robot.frames.len()).collect(),
            FrameSelection::Named(names) => names
                .iter()
                .map(|n| {
                    robot.frame(n).ok_or_else(|| UnknownFrame {
                        name: n.clone(),
                        known: robot
                            .frames
                            .iter()
                            .map(|f| f.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?,
        };
        chosen.sort_unstable();
        chosen.dedup();
        Ok(chosen)
    }
}

impl Robot {
    /// The frames no other frame hangs from, in order: the DH tool, a URDF's end links.
    pub fn tip_frames(&self) -> Vec<usize> {
        let mut parent = vec![false; self.frames.len()];
        for f in &self.frames {
            if let Some(p) = f.parent {
                parent[p] = true;
            }
        }
        (0..self.frames.len()).filter(|&i| !parent[i]).collect()
    }

    /// The frame of this name (the model file's spelling, or its identifier in generated
    /// code, [`Robot::frame_identifiers`]).
    pub fn frame(&self, name: &str) -> Option<usize> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .or_else(|| self.frame_identifiers().iter().position(|i| i == name))
    }

    /// Each frame's name as a Rust identifier, unique: lower case, every character other
    /// than `a-z0-9_` an underscore, `f_` before a leading digit, `_2`, `_3`… after a
    /// name taken before.
    pub fn frame_identifiers(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::with_capacity(self.frames.len());
        for f in &self.frames {
            let mut id: String = f
                .name
                .to_lowercase()
                .chars()
                .map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' })
                .collect();
            if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
                id = format!("f_{id}");
            }
            let stem = id.clone();
            let mut k = 2;
            while out.contains(&id) {
                id = format!("{stem}_{k}");
                k += 1;
            }
            out.push(id);
        }
        out
    }

    /// World ← frame `f` at body poses `bodies` (joint order) and frame 0's pose `base`.
    pub fn frame_pose(&self, f: usize, base: &Pose, bodies: &[Pose]) -> Pose {
        let frame = &self.frames[f];
        frame.body.map_or(*base, |b| bodies[b]) * frame.placement
    }
}
