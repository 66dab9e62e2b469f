//! Typed ids of the model's entities and the list that they index, so that a gear cannot be
//! looked up with a mesh's number.

use std::marker::PhantomData;
use std::ops::{Index, IndexMut};

/// An id: a position in the model's list of its kind.
pub trait Id: Copy {
    fn new(index: usize) -> Self;
    fn index(self) -> usize;
}

macro_rules! ids {
    ($($(#[$doc:meta])* $name:ident;)*) => {
        $(
            $(#[$doc])*
            #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
            pub struct $name(pub usize);

            impl Id for $name {
                fn new(index: usize) -> Self {
                    $name(index)
                }
                fn index(self) -> usize {
                    self.0
                }
            }
        )*
    };
}

ids! {
    /// A gear (planets included).
    GearId;
    /// What turns: a gear or the carrier of a planetary set; the gears come first, then the
    /// carriers in the order of their sets.
    MemberId;
    /// A rigid body: the gears on one shaft body share its translations; a carrier is its own.
    BodyId;
    MeshId;
    BearingId;
    ShaftId;
    ClutchId;
    BrakeId;
    PortId;
    BeamId;
    StageId;
    /// A planetary set.
    SetId;
    /// A design angle of `[[parameter]]`.
    DesignAngleId;
}

impl From<GearId> for MemberId {
    fn from(g: GearId) -> MemberId {
        MemberId(g.0)
    }
}

/// The entities of one kind, indexed by their id.
#[derive(Debug, Clone, PartialEq)]
pub struct Entities<I, T> {
    items: Vec<T>,
    id: PhantomData<I>,
}

impl<I: Id, T> Entities<I, T> {
    pub fn new(items: Vec<T>) -> Self {
        Entities { items, id: PhantomData }
    }

    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    pub fn push(&mut self, item: T) -> I {
        self.items.push(item);
        I::new(self.items.len() - 1)
    }

    pub fn ids(&self) -> impl Iterator<Item = I> + Clone {
        (0..self.items.len()).map(I::new)
    }

    /// The entities with their ids.
    pub fn iter(&self) -> impl Iterator<Item = (I, &T)> {
        self.items.iter().enumerate().map(|(i, t)| (I::new(i), t))
    }

    pub fn values(&self) -> std::slice::Iter<'_, T> {
        self.items.iter()
    }

    pub fn values_mut(&mut self) -> std::slice::IterMut<'_, T> {
        self.items.iter_mut()
    }

    /// The first entity for which `pred` holds.
    pub fn position(&self, pred: impl Fn(&T) -> bool) -> Option<I> {
        self.items.iter().position(pred).map(I::new)
    }
}

impl<I: Id, T> Index<I> for Entities<I, T> {
    type Output = T;
    fn index(&self, id: I) -> &T {
        &self.items[id.index()]
    }
}

impl<I: Id, T> IndexMut<I> for Entities<I, T> {
    fn index_mut(&mut self, id: I) -> &mut T {
        &mut self.items[id.index()]
    }
}
