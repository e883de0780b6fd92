//! Mesh files from bytes: STL (binary or ASCII) and Wavefront OBJ (every object,
//! faces triangulated). The bindings read the files; the core parses them, so that
//! the reader is fuzzed and tested without a disk.

use super::shape::Shape;
use crate::lie::Vec3;

/// Where mesh files come from: the bindings resolve a name (relative to a scene file,
/// `package://` in URDF) and read it; a failure is a message naming the file.
pub trait MeshSource {
    fn bytes(&self, file: &str) -> std::result::Result<Vec<u8>, String>;
}

/// Text given without a folder has no files to read.
impl MeshSource for () {
    fn bytes(&self, file: &str) -> std::result::Result<Vec<u8>, String> {
        Err(format!(
            "'{file}' cannot be read: this text was given without a folder"
        ))
    }
}

/// The mesh formats read, chosen by the file name's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    Stl,
    Obj,
}

impl MeshFormat {
    /// The format of a file named `name`, if its extension is known.
    pub fn of(name: &str) -> Option<MeshFormat> {
        let ext = name.rsplit('.').next()?.to_ascii_lowercase();
        match ext.as_str() {
            "stl" => Some(MeshFormat::Stl),
            "obj" => Some(MeshFormat::Obj),
            _ => None,
        }
    }
}

/// A mesh shape from the file's bytes with every vertex scaled by `scale`, or a
/// message saying why it cannot be read (the caller names the file).
pub fn parse_mesh(bytes: &[u8], format: MeshFormat, scale: Vec3) -> Result<Shape, String> {
    let (vertices, triangles) = match format {
        MeshFormat::Stl => {
            let mesh = stl_io::read_stl(&mut std::io::Cursor::new(bytes))
                .map_err(|e| format!("not a readable STL file: {e}"))?;
            let vertices: Vec<Vec3> = mesh
                .vertices
                .iter()
                .map(|v| [v[0] as f64, v[1] as f64, v[2] as f64])
                .collect();
            let triangles = mesh
                .faces
                .iter()
                .map(|f| f.vertices.map(|i| i as u32))
                .collect();
            (vertices, triangles)
        }
        MeshFormat::Obj => {
            let options = tobj::GPU_LOAD_OPTIONS;
            let (models, _) =
                tobj::load_obj_buf(&mut std::io::Cursor::new(bytes), &options, |_| {
                    // Materials do not matter for collision.
                    Ok(Default::default())
                })
                .map_err(|e| format!("not a readable OBJ file: {e}"))?;
            let mut vertices = Vec::new();
            let mut triangles = Vec::new();
            for model in models {
                let base = vertices.len() as u32;
                let m = model.mesh;
                vertices.extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
                triangles.extend(
                    m.indices
                        .chunks_exact(3)
                        .map(|t| [base + t[0], base + t[1], base + t[2]]),
                );
            }
            (vertices, triangles)
        }
    };
    if triangles.is_empty() {
        return Err("the mesh has no triangles".into());
    }
    let vertices = vertices
        .into_iter()
        .map(|v| [v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]])
        .collect();
    Shape::Mesh {
        vertices,
        triangles,
    }
    .validated()
    .map_err(|p| p.message)
}
