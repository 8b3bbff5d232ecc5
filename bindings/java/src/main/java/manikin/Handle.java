package manikin;

import com.sun.jna.Pointer;
import java.lang.ref.Cleaner;
import java.util.function.Consumer;

/**
 * One owned C handle: freed by close(), or by the Cleaner if the owner is collected unclosed
 * (a safety net; close() or try-with-resources is the way to release memory on time).
 */
final class Handle implements AutoCloseable {
  private static final Cleaner CLEANER = Cleaner.create();

  /** Frees the pointer once; holds no reference to the owner, so the owner can be collected. */
  private static final class Free implements Runnable {
    private Pointer pointer;
    private final Consumer<Pointer> free;

    Free(Pointer pointer, Consumer<Pointer> free) {
      this.pointer = pointer;
      this.free = free;
    }

    @Override
    public synchronized void run() {
      if (pointer != null) free.accept(pointer);
      pointer = null;
    }
  }

  private final Pointer pointer;
  private final Free free;
  private final Cleaner.Cleanable cleanable;
  private volatile boolean closed;

  Handle(Object owner, Pointer pointer, Consumer<Pointer> free) {
    this.pointer = pointer;
    this.free = new Free(pointer, free);
    this.cleanable = CLEANER.register(owner, this.free);
  }

  /** The pointer; IllegalStateException after close(). */
  Pointer get() {
    if (closed) throw new IllegalStateException("manikin object used after close()");
    return pointer;
  }

  @Override
  public void close() {
    closed = true;
    cleanable.clean();
  }
}
