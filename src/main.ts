import 'katex/dist/katex.min.css';
import './style.css';
import { startApp } from './ui/app';

startApp(document);
