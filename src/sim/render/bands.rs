//! One frame's pure pixel work spread over a few scoped threads: the image is cut into bands of
//! rows, dealt out in turn (thread k takes bands k, k + n, k + 2n, …, so that the sky at the top
//! and the busy floor below are shared alike), and every thread has joined before the frame is
//! delivered.
//!
//! Determinism: a band's pixels depend only on the frame's inputs and its own rows (random
//! numbers are drawn beforehand on the calling thread, in pixel order), and the bands write
//! disjoint rows, so the bytes are the same for any thread count. No actor logic runs here; the
//! arbiter waits for the frame as for any other function call.

/// `items` dealt out in turn into `threads` lists (at least one).
pub fn deal<T>(items: impl IntoIterator<Item = T>, threads: usize) -> Vec<Vec<T>> {
    let threads = threads.max(1);
    let mut hands: Vec<Vec<T>> = (0..threads).map(|_| Vec::new()).collect();
    for (index, item) in items.into_iter().enumerate() {
        if let Some(hand) = hands.get_mut(index % threads) {
            hand.push(item);
        }
    }
    hands.retain(|hand| !hand.is_empty());
    hands
}

/// Runs `work` on every item, each list of `hands` on its own thread (the first on the calling
/// thread), and returns when all are done. One list runs on the calling thread alone.
pub fn run<T: Send>(hands: Vec<Vec<T>>, work: impl Fn(T) + Sync) {
    let mut hands = hands.into_iter();
    let Some(own) = hands.next() else { return };
    let work = &work;
    let rest: Vec<Vec<T>> = hands.collect();
    if rest.is_empty() {
        own.into_iter().for_each(work);
        return;
    }
    std::thread::scope(|scope| {
        for hand in rest {
            scope.spawn(move || hand.into_iter().for_each(work));
        }
        own.into_iter().for_each(work);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn items_are_dealt_in_turn_and_all_run() {
        assert_eq!(deal(0..7, 3), vec![vec![0, 3, 6], vec![1, 4], vec![2, 5]]);
        assert_eq!(deal(0..2, 4), vec![vec![0], vec![1]]);
        let mut out = vec![0u32; 10];
        let hands = deal(out.chunks_mut(3).enumerate(), 3);
        run(hands, |(index, chunk)| chunk.iter_mut().for_each(|v| *v = index as u32 + 1));
        assert_eq!(out, vec![1, 1, 1, 2, 2, 2, 3, 3, 3, 4]);
    }
}
