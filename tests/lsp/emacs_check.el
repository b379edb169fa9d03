;;; emacs_check.el --- Checks editors/emacs/hatp-mode.el with eglot and `hatp lsp'  -*- lexical-binding: t; -*-
;;
;; Run by editor_test.cpp:
;;   HATP_EDITORS_EMACS=editors/emacs HATP_PROGRAM=build/hatp HATP_EMACS_FILE=x.hatp \
;;   HATP_EMACS_OUT=out.json emacs --batch -Q -l tests/lsp/emacs_check.el
;;
;; It loads hatp-mode as docs/editors.md says, opens the file, records the major mode and the
;; face of a keyword, connects eglot to `hatp lsp' (the entry hatp-mode adds to
;; eglot-server-programs), waits for flymake to show the server's diagnostics, and writes what it
;; saw as JSON.
(require 'json)
(add-to-list 'load-path (getenv "HATP_EDITORS_EMACS"))
(setq hatp-program (getenv "HATP_PROGRAM"))
(require 'hatp-mode)

(defvar hatp-check-result (list (cons 'errors nil)))
(defun hatp-check-record (key value) (push (cons key value) hatp-check-result))

(condition-case err
    (progn
      (find-file (getenv "HATP_EMACS_FILE"))
      (hatp-check-record 'mode (symbol-name major-mode))
      (font-lock-ensure)
      (goto-char (point-min))
      (search-forward "action ")
      (hatp-check-record 'action_face (format "%s" (get-text-property (- (point) 2) 'face)))
      (hatp-check-record 'name_face (format "%s" (get-text-property (point) 'face)))
      (require 'eglot)
      (hatp-check-record 'server_program (format "%S" (alist-get 'hatp-mode eglot-server-programs)))
      ;; What `M-x eglot' does once it has guessed the contact from eglot-server-programs.
      (let* ((contact (eglot--guess-contact)))
        (apply #'eglot contact))
      (hatp-check-record 'connected (if (eglot-current-server) t :json-false))
      (let ((deadline (+ (float-time) 20)))
        (while (and (null (flymake-diagnostics)) (< (float-time) deadline))
          (flymake-start)
          (accept-process-output nil 0.1)))
      (hatp-check-record
       'diagnostics
       (vconcat (mapcar (lambda (d)
                          (list (cons 'line (line-number-at-pos (flymake-diagnostic-beg d)))
                                (cons 'column (save-excursion (goto-char (flymake-diagnostic-beg d))
                                                               (- (point) (line-beginning-position))))
                                (cons 'type (format "%s" (flymake-diagnostic-type d)))
                                (cons 'text (flymake-diagnostic-text d))))
                        (flymake-diagnostics))))
      ;; eglot sends `shutdown' (an error response would signal here) and `exit', then
      ;; jsonrpc deletes the process without waiting, so its exit status says nothing.
      (eglot-shutdown (eglot-current-server))
      (hatp-check-record 'shut_down t))
  (error (push (format "%S" err) (alist-get 'errors hatp-check-result))))

(with-temp-file (getenv "HATP_EMACS_OUT")
  (insert (json-encode hatp-check-result)))
(kill-emacs 0)
